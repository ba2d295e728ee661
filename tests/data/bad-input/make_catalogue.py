#!/usr/bin/env python3
"""Writes the bad-input catalogue: project files that must be rejected, each with the error code
and the stroke id (or "") the report must name. catalogue.json lists them; test_cli checks each."""
import copy
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
BOOT = json.load(open(os.path.join(HERE, "..", "..", "..", "examples", "boot", "boot.sfold")))
CYLINDER = json.load(open(os.path.join(HERE, "..", "..", "..", "examples", "cylinder", "cylinder.sfold")))
for p in (BOOT, CYLINDER):
    for v in p["views"].values():
        v.pop("background", None)


def stroke(project, sid):
    for v in project["views"].values():
        for s in v["strokes"]:
            if s["id"] == sid:
                return s
    raise KeyError(sid)


def variant(base, change):
    p = copy.deepcopy(base)
    change(p)
    return p


cases = []


def case(name, code, sid, content):
    cases.append({"file": name + ".sfold", "code": code, "stroke": sid})
    with open(os.path.join(HERE, name + ".sfold"), "w") as f:
        f.write(content if isinstance(content, str) else json.dumps(content, indent=1))


def boot(change):
    return variant(BOOT, change)


# The file.
case("not-json", "not-json", "", "this is a sketch, honest\n")
case("empty-file", "not-json", "", "")
case("top-level-array", "not-json", "", "[1, 2, 3]\n")  # not a project object
case("wrong-format", "wrong-format", "", boot(lambda p: p.update(format="photoshop")))
case("newer-version", "unsupported-version", "", boot(lambda p: p.update(version=99)))
case("inches", "unsupported-units", "", boot(lambda p: p.update(units="in")))
case("no-views", "missing-field", "", boot(lambda p: p.pop("views")))
case("overflowing-coordinate", "non-finite-coordinate", "f-sil",
     json.dumps(BOOT).replace("[-48, 0]", "[-4.8e400, 0]", 1))
case("text-coordinate", "wrong-type", "f-sil", boot(lambda p: stroke(p, "f-sil")["points"].__setitem__(0, ["left", 0])))
case("closed-as-text", "wrong-type", "f-sil", boot(lambda p: stroke(p, "f-sil").update(closed="yes")))
case("duplicate-id", "duplicate-id", "f-top", boot(lambda p: stroke(p, "s-seam").update(id="f-top")))
case("one-point-seam", "too-few-points", "f-seam-front", boot(lambda p: stroke(p, "f-seam-front").update(points=[[0, 0]])))
case("huge-coordinate", "coordinate-out-of-range", "f-fold",
     boot(lambda p: stroke(p, "f-fold")["points"].__setitem__(0, [1e7, 150])))
case("negative-thickness", "bad-value", "", boot(lambda p: p["material"].update(thickness_mm=-1)))
case("zero-edge", "bad-value", "", boot(lambda p: p["settings"].update(target_edge_mm=0)))
case("negative-iterations", "bad-value", "", boot(lambda p: p["settings"].update(max_iterations=-3)))
# Pairs.
case("pair-unknown", "pair-unknown", "f-top", boot(lambda p: stroke(p, "f-top").update(pair="s-nothing")))
case("pair-same-view", "pair-same-view", "f-top",
     boot(lambda p: (stroke(p, "f-top").update(pair="f-sole"), stroke(p, "f-sole").update(pair="f-top"))))
case("pair-type-mismatch", "pair-type-mismatch", "f-seam-front",
     boot(lambda p: (stroke(p, "f-seam-front").update(pair="s-top"), stroke(p, "s-top").update(pair="f-seam-front"),
                     stroke(p, "f-top").pop("pair"))))
case("pair-not-symmetric", "pair-not-symmetric", "f-top", boot(lambda p: stroke(p, "s-top").pop("pair")))
case("pair-on-silhouette", "pair-on-silhouette", "f-sil",
     boot(lambda p: (stroke(p, "f-sil").update(pair="s-sil"), stroke(p, "s-sil").update(pair="f-sil"))))
# The sketch.
case("open-silhouette", "silhouette-not-closed", "f-sil", boot(lambda p: stroke(p, "f-sil").update(closed=False)))
case("bow-tie-silhouette", "silhouette-self-intersecting", "s-sil",
     boot(lambda p: stroke(p, "s-sil").update(points=[[-50, 0], [50, 200], [50, 0], [-50, 200]])))
case("flat-silhouette", "silhouette-zero-area", "s-sil",
     boot(lambda p: stroke(p, "s-sil").update(points=[[-50, 0], [0, 100], [50, 200]])))
case("one-view-only", "too-few-silhouette-views", "",
     boot(lambda p: [p["views"]["side"].update(strokes=[])]))
case("seam-outside", "feature-outside-silhouette", "f-seam-front",
     boot(lambda p: stroke(p, "f-seam-front").update(points=[[300, 200], [300, 0]])))
case("views-apart", "views-disagree", "",
     boot(lambda p: [pt.__setitem__(1, pt[1] + 1000) for pt in stroke(p, "s-sil")["points"]]))
# A fold bends 15 x thickness_mm of surface on its left; under the top border, or in leather this
# thick, the boot's fold has no room for it.
case("fold-under-the-top", "fold-no-room", "f-fold",
     boot(lambda p: [pt.__setitem__(1, pt[1] + 42) for pt in stroke(p, "f-fold")["points"]]))
case("thick-leather-fold", "fold-no-room", "f-fold", boot(lambda p: p["material"].update(thickness_mm=8)))
# Fabrication fields (docs/format.md): allowances 0 to 50 mm, an edge finish borders know, pieces
# on a panel each.
case("negative-seam-allowance", "bad-value", "", boot(lambda p: p["material"].update(seam_allowance_mm=-2)))
case("nan-allowance", "wrong-type", "s-seam", boot(lambda p: stroke(p, "s-seam").update(allowance_mm="NaN")))
case("eighty-mm-allowance", "bad-value", "f-top", boot(lambda p: stroke(p, "f-top").update(allowance_mm=80)))
case("unknown-edge", "bad-value", "s-top", boot(lambda p: stroke(p, "s-top").update(edge="zigzag")))
case("piece-off-model", "piece-off-model", "", boot(lambda p: p.update(pieces=[{"name": "tongue", "view": "side", "point": [400, 400]}])))
case("two-pieces-one-panel", "pieces-share-a-panel", "",
     boot(lambda p: p.update(pieces=[{"name": "quarter", "view": "side", "point": [70, 40]},
                                     {"name": "heel", "view": "side", "point": [80, 30]}])))
# The pipeline.
case("cylinder-closed", "panel-not-disk", "",
     variant(CYLINDER, lambda p: p["views"]["front"].update(strokes=[s for s in p["views"]["front"]["strokes"] if s["type"] == "silhouette"])))

def dense_silhouette(p):
    # The front silhouette resampled to over 100,000 points along its own segments.
    sil = stroke(p, "f-sil")
    pts, out = sil["points"], []
    per = 100000 // len(pts) + 1
    for i, a in enumerate(pts):
        b = pts[(i + 1) % len(pts)]
        out += [[round(a[0] + (b[0] - a[0]) * k / per, 3), round(a[1] + (b[1] - a[1]) * k / per, 3)] for k in range(per)]
    sil["points"] = out


case("hundred-thousand-points", "too-many-points", "f-sil", json.dumps(boot(dense_silhouette), separators=(",", ":")))


with open(os.path.join(HERE, "catalogue.json"), "w") as f:
    json.dump(cases, f, indent=1)
    f.write("\n")
print(len(cases), "cases")
