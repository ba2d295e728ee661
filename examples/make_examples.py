#!/usr/bin/env python3
"""Writes the example projects (examples/<name>/<name>.sfold) from the shapes below.

The shapes are drawn as a designer would: smooth outlines sampled every few millimetres,
features on top. Units are mm; canvas axes as in docs/format.md. Rerun after editing a
shape, then regenerate the concept art with build/bin/sketchfold-concept-art.
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def r(x):
    return round(x, 3)


def pts(seq):
    return [[r(u), r(v)] for u, v in seq]


def catmull_rom(control, samples_per_span=6, closed=False):
    """A smooth curve through the control points (centripetal-free uniform Catmull-Rom)."""
    out = []
    n = len(control)
    spans = n if closed else n - 1
    for i in range(spans):
        p0 = control[(i - 1) % n] if closed or i > 0 else control[0]
        p1 = control[i % n]
        p2 = control[(i + 1) % n]
        p3 = control[(i + 2) % n] if closed or i + 2 < n else control[-1]
        for s in range(samples_per_span):
            t = s / samples_per_span
            t2, t3 = t * t, t * t * t
            out.append(tuple(0.5 * ((2 * p1[k]) + (-p0[k] + p2[k]) * t + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * t2 +
                                    (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * t3) for k in range(2)))
    if not closed:
        out.append(tuple(control[-1]))
    return out


def polyline(*corners_and_curves):
    """Concatenates pieces (lists of points), dropping repeated joints."""
    out = []
    for piece in corners_and_curves:
        for p in piece:
            if not out or (abs(out[-1][0] - p[0]) > 1e-9 or abs(out[-1][1] - p[1]) > 1e-9):
                out.append(p)
    if len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


def clamp(points, u0, v0, u1, v1):
    """Keeps a spline inside the extent the views share (a spline may overshoot its control points)."""
    return polyline([(min(max(u, u0), u1), min(max(v, v0), v1)) for u, v in points])


def inset(points, distance, toward):
    """The curve `distance` mm inside an open curve: each point moved along its normal, on the side of `toward`."""
    out = []
    for i, (u, v) in enumerate(points):
        (ua, va), (ub, vb) = points[max(0, i - 1)], points[min(len(points) - 1, i + 1)]
        length = math.hypot(ub - ua, vb - va)
        nu, nv = -(vb - va) / length, (ub - ua) / length
        if (toward[0] - u) * nu + (toward[1] - v) * nv < 0:
            nu, nv = -nu, -nv
        out.append((u + distance * nu, v + distance * nv))
    return out


def stroke(id, type, points, closed=False, pair=None, bulge=None, edge=None):
    s = {"id": id, "type": type, "closed": closed, "points": pts(points)}
    if pair:
        s["pair"] = pair
    if bulge:
        s["fold"] = {"bulge": bulge}
    if edge:
        s["edge"] = edge
    return s


def project(name, views, settings=None, material=None):
    return {
        "format": "sketchfold",
        "version": 1,
        "name": name,
        "units": "mm",
        "material": material or {"thickness_mm": 1.4, "fold_angle_deg": 60},
        "settings": settings or {"target_edge_mm": 6, "max_iterations": 10, "developable_threshold_deg_per_m2": 5},
        "views": views,
    }


def art(view, name, bounds, mm_per_px=0.5):
    (u0, v0, u1, v1) = bounds
    return {"image": f"art/{name}-{view}.png", "origin_mm": [u0, v0], "mm_per_px": mm_per_px, "opacity": 0.5}


def cylinder():
    rad, h = 40.0, 100.0
    circle = [(rad * math.cos(2 * math.pi * k / 96), rad * math.sin(2 * math.pi * k / 96)) for k in range(96)]
    rect_front = [(-rad, 0), (rad, 0), (rad, h), (-rad, h)]
    rect_side = [(-rad, 0), (rad, 0), (rad, h), (-rad, h)]
    return project("calibration cylinder", {
        "front": {"background": art("front", "cylinder", (-60, -20, 60, 120)), "strokes": [
            stroke("f-sil", "silhouette", rect_front, closed=True),
            stroke("f-top", "border", [(-rad, h), (rad, h)]),
            stroke("f-bottom", "border", [(-rad, 0), (rad, 0)]),
            stroke("f-seam", "seam", [(0, h), (0, 0)]),
        ]},
        "side": {"strokes": [stroke("s-sil", "silhouette", rect_side, closed=True)]},
        "top": {"strokes": [stroke("t-sil", "silhouette", circle, closed=True)]},
    }, settings={"target_edge_mm": 5, "max_iterations": 10, "developable_threshold_deg_per_m2": 5})


def box():
    # An open tray cut as a pattern maker cuts one: a seam down each vertical corner (drawn in
    # the front and the side view as a pair, since each view sees two corners edge-on, one
    # behind the other), so its one piece is a cross that lies flat exactly.
    w, d, h = 60.0, 40.0, 60.0
    corners = [("right-front", w, -d), ("right-back", w, d), ("left-back", -w, d), ("left-front", -w, -d)]
    return project("calibration box (open tray, seamed at its corners)", {
        "front": {"background": art("front", "box", (-80, -20, 80, 80)), "strokes": [
            stroke("f-sil", "silhouette", [(-w, 0), (w, 0), (w, h), (-w, h)], closed=True),
            stroke("f-top", "border", [(-w, h), (w, h)]),
        ] + [stroke("f-corner-" + name, "seam", [(x, h), (x, 0)], pair="s-corner-" + name) for name, x, _ in corners]},
        "side": {"strokes": [stroke("s-sil", "silhouette", [(-d, 0), (d, 0), (d, h), (-d, h)], closed=True)]
                 + [stroke("s-corner-" + name, "seam", [(y, h), (y, 0)], pair="f-corner-" + name) for name, _, y in corners]},
        "top": {"strokes": [stroke("t-sil", "silhouette", [(-w, -d), (w, -d), (w, d), (-w, d)], closed=True)]},
    })


def boot():
    # Side view: u = y (toe toward -y, the front viewer), v = z.
    side = polyline(
        [(110, 0), (-150, 0)],
        catmull_rom([(-150, 0), (-162, 16), (-150, 38), (-110, 55), (-60, 78), (-22, 115), (-18, 160), (-25, 200)], 5),
        [(-25, 200), (75, 200)],
        catmull_rom([(75, 200), (80, 150), (88, 100), (104, 50), (110, 20), (110, 0)], 5),
    )
    front = polyline(
        [(-48, 0), (48, 0)],
        catmull_rom([(48, 0), (51, 22), (46, 60), (40, 110), (41, 160), (44, 200)], 5),
        [(44, 200), (-44, 200)],
        catmull_rom([(-44, 200), (-41, 160), (-40, 110), (-46, 60), (-51, 22), (-48, 0)], 5),
    )
    boot = project("ankle boot", {
        "front": {"background": art("front", "boot", (-80, -20, 80, 220)), "strokes": [
            stroke("f-sil", "silhouette", front, closed=True),
            # The top edge is turned under; the sole edge is pulled under the last.
            stroke("f-top", "border", [(-44, 200), (44, 200)], pair="s-top", edge="folded"),
            stroke("f-sole", "border", [(-48, 0), (48, 0)], pair="s-sole", edge="lasting"),
            stroke("f-seam-front", "seam", [(0, 200), (0, 0)]),
            stroke("f-fold", "fold", catmull_rom([(-36, 150), (-12, 158), (14, 162), (36, 156)], 6), bulge="out"),
        ]},
        "side": {"background": art("side", "boot", (-190, -20, 130, 220)), "strokes": [
            stroke("s-sil", "silhouette", side, closed=True),
            stroke("s-top", "border", [(-25, 200), (75, 200)], pair="f-top"),
            stroke("s-sole", "border", [(110, 0), (-150, 0)], pair="f-sole"),
            stroke("s-seam", "seam", catmull_rom([(30, 200), (24, 140), (-2, 90), (-34, 40), (-44, 0)], 6)),
        ]},
    }, material={"thickness_mm": 1.4, "fold_angle_deg": 60, "name": "calf 1.4 mm"})
    boot["size"] = "EU 39"
    # Side view: the toe is at -u, the heel at +u.
    boot["pieces"] = [{"name": "vamp", "view": "side", "point": [-100, 30], "quantity": 1},
                      {"name": "quarter", "view": "side", "point": [70, 40], "quantity": 1}]
    return boot


def doctor_bag():
    # Built as a doctor bag is: a body that wraps from the frame down the front, across the bottom
    # and up the back, and two end gussets. The closed seam along the whole side outline (arch
    # and bottom) cuts the body (the side outline's wall) from both ends (the front outline's
    # sides' walls); the top opening is where the frame goes.
    front = polyline(
        catmull_rom([(-172, 0), (172, 0)], 1),
        catmull_rom([(172, 0), (180, 8), (170, 110), (150, 215)], 6),
        catmull_rom([(150, 215), (90, 240), (0, 250), (-90, 240), (-150, 215)], 6),
        catmull_rom([(-150, 215), (-170, 110), (-180, 8), (-172, 0)], 6),
    )
    # The frame closes the top: seen from the side the bag comes to a ridge at its top.
    side = polyline(
        [(-82, 0), (82, 0)],
        catmull_rom([(82, 0), (90, 10), (70, 120), (30, 230), (0, 250)], 6),
        catmull_rom([(0, 250), (-30, 230), (-70, 120), (-90, 10), (-82, 0)], 6),
    )
    front = clamp(front, -180, 0, 180, 250)
    side = clamp(side, -90, 0, 90, 250)
    front_top = catmull_rom([(150, 215), (90, 240), (0, 250), (-90, 240), (-150, 215)], 6)
    bag = project("doctor bag", {
        "front": {"background": art("front", "doctor-bag", (-200, -20, 200, 270)), "strokes": [
            stroke("f-sil", "silhouette", front, closed=True),
            stroke("f-opening", "border", front_top, edge="folded"),
        ]},
        "side": {"background": art("side", "doctor-bag", (-110, -20, 110, 270)), "strokes": [
            stroke("s-sil", "silhouette", side, closed=True),
            stroke("s-gussets", "seam", side, closed=True),
        ]},
    }, material={"thickness_mm": 1.6, "fold_angle_deg": 60, "name": "calf 1.6 mm"})
    bag["symmetry"] = "x"
    bag["pieces"] = [{"name": "body", "view": "front", "point": [0, 120], "quantity": 1},
                     {"name": "end gusset", "view": "side", "point": [0, 120], "quantity": 1}]
    return bag


def purse():
    # Seamed as a purse maker seams one: a front and a back panel (the side outline's walls) joined
    # by a gusset that runs round the rim, down one side, under the rounded bottom and up the
    # other (the front outline's U, drawn along it). The flap is a seam across the front panel.
    rim = catmull_rom([(-110, 140), (-106, 70), (-80, 22), (-40, 3), (0, 0), (40, 3), (80, 22), (106, 70), (110, 140)], 5)
    front = polyline([(-110, 140), (110, 140)][::-1], rim)
    # Seen from the side the purse swells to 70 mm and stands on a 36 mm wide bottom: the gusset
    # is that wide under the purse and narrows to the opening.
    side = polyline(
        [(8, 140), (-8, 140)],
        catmull_rom([(-8, 140), (-30, 90), (-35, 50), (-27, 14), (-18, 0)], 5),
        [(-18, 0), (18, 0)],
        catmull_rom([(18, 0), (27, 14), (35, 50), (30, 90), (8, 140)], 5),
    )
    front = clamp(front, -110, 0, 110, 140)
    side = clamp(side, -35, 0, 35, 140)
    gusset = [p for p in front if p[1] < 140 or abs(p[0]) >= 110]
    gusset = [(-110, 140)] + [p for p in gusset if p != (-110, 140) and p != (110, 140)] + [(110, 140)]
    purse = project("purse", {
        "front": {"background": art("front", "purse", (-130, -20, 130, 160)), "strokes": [
            stroke("f-sil", "silhouette", front, closed=True),
            stroke("f-opening", "border", [(-110, 140), (110, 140)], pair="s-opening", edge="folded"),
            # The flap: a seam from the opening down, across and back up, so both panels are disks.
            stroke("f-flap-seam", "seam", catmull_rom([(-77, 140), (-80, 104), (-40, 84), (0, 80), (40, 84), (80, 104), (77, 140)], 6)),
            stroke("f-gusset", "seam", gusset),
        ]},
        "side": {"background": art("side", "purse", (-50, -20, 50, 160)), "strokes": [
            stroke("s-sil", "silhouette", side, closed=True),
            stroke("s-opening", "border", [(-8, 140), (8, 140)], pair="f-opening"),
        ]},
    }, material={"thickness_mm": 1.2, "fold_angle_deg": 60, "name": "lamb nappa 1.2 mm"})
    return purse


def tote():
    # A tote as a bag maker builds one: front and back panels joined by a U-shaped gusset strip
    # that runs down one side, across the bottom and up the other. The gusset seam is drawn along
    # the front outline, so it cuts the outline's sides and bottom (the gusset's wall) from the
    # front and back panels along both of its edges.
    wb, wt, d, h = 140.0, 170.0, 55.0, 250.0
    front = [(0, 0), (wb, 0), (wt, h), (-wt, h), (-wb, 0)]  # drawn from the middle of the bottom
    return project("U-gusset tote", {
        "front": {"background": art("front", "tote", (-200, -20, 200, 270)), "strokes": [
            stroke("f-sil", "silhouette", front, closed=True),
            stroke("f-opening", "border", [(-wt, h), (wt, h)], edge="folded"),
            stroke("f-gusset", "seam", [(-wt, h), (-wb, 0), (0, 0), (wb, 0), (wt, h)]),
        ]},
        "side": {"background": art("side", "tote", (-80, -20, 80, 270)), "strokes": [
            stroke("s-sil", "silhouette", [(-d, 0), (d, 0), (d, h), (-d, h)], closed=True),
        ]},
    }, material={"thickness_mm": 1.2, "fold_angle_deg": 60, "name": "veg-tan 1.2 mm"})


def duffel():
    # A duffel: a tube closed by two round ends and opened by a zip along its top. The side view
    # sees the round end; the closed seam drawn along its outline cuts the tube from both ends.
    # The zip runs along the top of the front outline, where the tube touches it along one line.
    rad, half = 110.0, 230.0
    circle = [(rad * math.cos(2 * math.pi * k / 96 - math.pi / 2), rad + rad * math.sin(2 * math.pi * k / 96 - math.pi / 2))
              for k in range(96)]
    return project("duffel with round ends", {
        "front": {"background": art("front", "duffel", (-260, -20, 260, 240)), "strokes": [
            stroke("f-sil", "silhouette", [(-half, 0), (half, 0), (half, 2 * rad), (-half, 2 * rad)], closed=True),
            stroke("f-zip", "seam", [(-half, 2 * rad), (half, 2 * rad)]),
        ]},
        "side": {"background": art("side", "duffel", (-140, -20, 140, 240)), "strokes": [
            stroke("s-sil", "silhouette", circle, closed=True),
            stroke("s-ends", "seam", circle, closed=True),
        ]},
    }, material={"thickness_mm": 1.2, "fold_angle_deg": 60, "name": "waxed canvas"})


def main():
    for name, make in [("cylinder", cylinder), ("box", box), ("boot", boot), ("doctor-bag", doctor_bag), ("purse", purse),
                       ("tote", tote), ("duffel", duffel)]:
        folder = os.path.join(HERE, name)
        os.makedirs(os.path.join(folder, "art"), exist_ok=True)
        with open(os.path.join(folder, name + ".sfold"), "w") as f:
            json.dump(make(), f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
