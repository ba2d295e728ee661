#!/usr/bin/env python3
"""Writes replay files (tests/gui/REPLAY.md) that draw the boot, the doctor bag and the tote from scratch."""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "..", "..", "examples")


def replay(name):
    project = json.load(open(os.path.join(EXAMPLES, name, name + ".sfold")))
    actions = []
    kinds = {"silhouette": "sil", "border": "border", "seam": "seam", "fold": "fold"}
    counts, app_id = {}, {}  # the application's ids: view letter, type, running number
    for view, content in project["views"].items():
        if "background" in content:
            actions.append({"do": "background", "view": view,
                            "image": os.path.join("../../../examples", name, content["background"]["image"])})
    # Silhouettes first in every view, then the features, in the file's order.
    for wanted in (["silhouette"], ["border", "seam", "fold"]):
        for view, content in project["views"].items():
            for s in content["strokes"]:
                if s["type"] not in wanted:
                    continue
                actions.append({"do": "tool", "tool": s["type"]})
                actions.append({"do": "stroke", "view": view, "points": s["points"]})
                key = (view, s["type"])
                counts[key] = counts.get(key, 0) + 1
                app_id[s["id"]] = "%s-%s-%d" % (view[0], kinds[s["type"]], counts[key])
                if s["type"] == "fold" and s.get("fold", {}).get("bulge", "out") == "in":
                    actions.append({"do": "flip-fold", "view": view, "at": s["points"][len(s["points"]) // 2]})
    paired = set()
    for content in project["views"].values():
        for s in content["strokes"]:
            if s.get("pair") and s["pair"] not in paired:
                actions.append({"do": "pair", "a": app_id[s["id"]], "b": app_id[s["pair"]]})
                paired.add(s["id"])
    actions.append({"do": "save", "path": name + "-replayed.sfold"})
    return {"example": name, "actions": actions}


for name in ["boot", "doctor-bag", "tote"]:
    with open(os.path.join(HERE, name + ".json"), "w") as f:
        json.dump(replay(name), f, indent=1)
        f.write("\n")
