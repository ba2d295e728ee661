#!/usr/bin/env python3
"""Writes a seeded, reproducible corpus of sketchfold designs (issue 21) into OUTDIR.

Families of leather goods, each drawn in two or three views with varied proportions, corner
radii, borders, seams and folds, every design also in a hand-traced variant (points every
0.5-2 mm, 0.1-0.5 mm of jitter, one view's extent off by up to 1 mm), as a tablet or a
vectorized scan gives them. Half of each family (odd variant numbers) is the validation set:
never tune on it (bench_corpus.py reports the two halves apart).

    make_corpus.py OUTDIR [--per-family N] [--seed S] [--habits]

--habits writes the traced variant with a person's drawing habits instead (habits_traced).

Writes OUTDIR/<family>/<family>-<k>[-traced].sfold and OUTDIR/index.json (family, name, split).
"""
import argparse
import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples"))
from make_examples import catmull_rom, clamp, inset, polyline, project, stroke  # noqa: E402


def arc(cx, cy, r, a0, a1, step_mm=3.0):
    n = max(2, int(abs(a1 - a0) * r / step_mm) + 1)
    return [(cx + r * math.cos(a0 + (a1 - a0) * k / (n - 1)), cy + r * math.sin(a0 + (a1 - a0) * k / (n - 1))) for k in range(n)]


def rounded_rect(u0, v0, u1, v1, r_bottom, r_top):
    """Counter-clockwise from the bottom edge; radii clipped to the half sizes."""
    rb = min(r_bottom, 0.49 * (u1 - u0), 0.49 * (v1 - v0))
    rt = min(r_top, 0.49 * (u1 - u0), 0.49 * (v1 - v0))
    pts = []
    pts += arc(u0 + rb, v0 + rb, rb, math.pi, 1.5 * math.pi) if rb > 0 else [(u0, v0)]
    pts += arc(u1 - rb, v0 + rb, rb, 1.5 * math.pi, 2 * math.pi) if rb > 0 else [(u1, v0)]
    pts += arc(u1 - rt, v1 - rt, rt, 0, 0.5 * math.pi) if rt > 0 else [(u1, v1)]
    pts += arc(u0 + rt, v1 - rt, rt, 0.5 * math.pi, math.pi) if rt > 0 else [(u0, v1)]
    return polyline(pts)


def trapezoid(w_bottom, w_top, h, r_bottom):
    """A bag's front: narrower or wider at the top, rounded bottom corners."""
    rb = min(r_bottom, 0.45 * w_bottom, 0.45 * h)
    pts = arc(-w_bottom + rb, rb, rb, math.pi, 1.5 * math.pi) if rb > 0 else [(-w_bottom, 0)]
    pts += arc(w_bottom - rb, rb, rb, 1.5 * math.pi, 2 * math.pi) if rb > 0 else [(w_bottom, 0)]
    pts += [(w_top, h), (-w_top, h)]
    return polyline(pts)


def ellipse(a, b, n=64):
    return [(a * math.cos(2 * math.pi * k / n), b * math.sin(2 * math.pi * k / n)) for k in range(n)]


def extent(points, axis):
    values = [p[axis] for p in points]
    return min(values), max(values)


def views(front=None, side=None, top=None):
    out = {}
    for name, strokes in (("front", front), ("side", side), ("top", top)):
        if strokes:
            out[name] = {"strokes": strokes}
    return out


# --- families -----------------------------------------------------------------------------


def boot(rng, kind):
    h = {"ankle": rng.uniform(150, 220), "chelsea": rng.uniform(180, 260), "knee-high": rng.uniform(360, 470)}[kind]
    toe, heel = rng.uniform(130, 170), rng.uniform(80, 115)
    half = rng.uniform(40, 52)
    shaft = rng.uniform(0.8, 1.0) * half
    instep = rng.uniform(50, 70)
    s = h / 200.0
    side = polyline(
        [(heel, 0), (-toe, 0)],
        clamp(catmull_rom([(-toe, 0), (-toe - 10, 16), (-toe, 38), (-toe + 40, instep), (-toe + 95, instep + 25),
                           (-25, 115 * s), (-20, 160 * s), (-25, h)], 5), -toe - 12, 0, heel, h),
        [(-25, h), (heel - 35, h)],
        clamp(catmull_rom([(heel - 35, h), (heel - 30, 0.75 * h), (heel - 22, 0.5 * h), (heel - 6, 0.25 * h), (heel, 20), (heel, 0)], 5),
              -toe - 12, 0, heel, h),
    )
    front = polyline(
        [(-half, 0), (half, 0)],
        clamp(catmull_rom([(half, 0), (half + 3, 22), (half - 2, 60), (shaft, 0.55 * h), (shaft + 1, 0.8 * h), (shaft + 3, h)], 5),
              -half - 3, 0, half + 3, h),
        [(shaft + 3, h), (-shaft - 3, h)],
        clamp(catmull_rom([(-shaft - 3, h), (-shaft - 1, 0.8 * h), (-shaft, 0.55 * h), (-half + 2, 60), (-half - 3, 22), (-half, 0)], 5),
              -half - 3, 0, half + 3, h),
    )
    fu0, fu1 = extent(front, 0)
    f = [stroke("f-sil", "silhouette", front, closed=True),
         stroke("f-top", "border", [(-shaft - 3, h), (shaft + 3, h)], pair="s-top"),
         stroke("f-sole", "border", [(-half, 0), (half, 0)], pair="s-sole")]
    sd = [stroke("s-sil", "silhouette", side, closed=True),
          stroke("s-top", "border", [(-25, h), (heel - 35, h)], pair="f-top"),
          stroke("s-sole", "border", [(heel, 0), (-toe, 0)], pair="f-sole")]
    if rng.random() < 0.8:
        f.append(stroke("f-seam-front", "seam", [(0, h), (0, 0)]))
    if rng.random() < 0.7:
        x = rng.uniform(0.1, 0.4) * heel
        sd.append(stroke("s-seam", "seam", catmull_rom([(x, h), (x - 6, 0.7 * h), (-0.1 * toe, 0.45 * h), (-0.3 * toe, 0.2 * h), (-0.3 * toe - 8, 0)], 6)))
    if kind == "chelsea" and rng.random() < 0.8:  # the elastic gusset's seam on the side
        g = rng.uniform(0.55, 0.75) * h
        sd.append(stroke("s-gusset", "seam", catmull_rom([(-10, h), (-4, g), (8, g - 20), (20, h)], 6)))
    if kind == "ankle" and rng.random() < 0.6:
        z = rng.uniform(0.7, 0.8) * h
        f.append(stroke("f-fold", "fold", catmull_rom([(-shaft + 8, z), (-10, z + 6), (12, z + 8), (shaft - 8, z + 4)], 6),
                        bulge=rng.choice(["out", "in"])))
    return views(f, sd)


def tote(rng):
    w, h, d = rng.uniform(130, 200), rng.uniform(220, 340), rng.uniform(40, 80)
    flare = rng.uniform(0, 30)
    front = trapezoid(w, w + flare, h, rng.uniform(0, 25))
    side = trapezoid(d, d, h, rng.uniform(0, 15))
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-top", "border", [(-w - flare, h), (w + flare, h)])]
    if rng.random() < 0.5:
        f.append(stroke("f-seam", "seam", [(0, h), (0, 0)]))
    top = [stroke("t-sil", "silhouette", rounded_rect(-w - flare, -d, w + flare, d, 10, 10), closed=True)] if rng.random() < 0.5 else None
    return views(f, [stroke("s-sil", "silhouette", side, closed=True)], top)


def bucket(rng):
    w, h = rng.uniform(110, 160), rng.uniform(200, 300)
    d = rng.uniform(0.6, 1.0) * w
    rb = rng.uniform(0.3, 0.6)
    front = trapezoid(w, w, h, rb * w)
    side = trapezoid(d, d, h, rb * d)
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-top", "border", [(-w, h), (w, h)], pair="s-top")]
    s = [stroke("s-sil", "silhouette", side, closed=True), stroke("s-top", "border", [(-d, h), (d, h)], pair="f-top")]
    if rng.random() < 0.7:  # a separate bottom, sewn on with a paired seam
        zb = rng.uniform(0.12, 0.25) * h
        f.append(stroke("f-bottom-seam", "seam", [(-w - 5, zb), (w + 5, zb)], pair="s-bottom-seam"))
        s.append(stroke("s-bottom-seam", "seam", [(-d - 5, zb), (d + 5, zb)], pair="f-bottom-seam"))
    f.append(stroke("f-seam", "seam", [(0, h), (0, 0)]))
    return views(f, s, [stroke("t-sil", "silhouette", ellipse(w, d), closed=True)])


def messenger(rng):
    w, h, d = rng.uniform(150, 210), rng.uniform(180, 260), rng.uniform(35, 60)
    r = rng.uniform(0, 30)
    g = rng.uniform(6, 14)
    f = [stroke("f-sil", "silhouette", rounded_rect(-w, 0, w, h, r, r * rng.uniform(0, 1)), closed=True),
         stroke("f-top", "border", [(-w, h), (w, h)]),
         stroke("f-gusset-left", "seam", [(-w + g, h), (-w + g, 0)]),
         stroke("f-gusset-right", "seam", [(w - g, h), (w - g, 0)])]
    return views(f, [stroke("s-sil", "silhouette", rounded_rect(-d, 0, d, h, min(r, d * 0.8), 0), closed=True)],
                 [stroke("t-sil", "silhouette", rounded_rect(-w, -d, w, d, 0, 0), closed=True)] if rng.random() < 0.6 else None)


def doctor_bag(rng):
    w, h, d = rng.uniform(140, 190), rng.uniform(200, 260), rng.uniform(70, 95)
    ridge = rng.uniform(0.85, 0.95) * h
    front = clamp(polyline(
        catmull_rom([(-w + 8, 0), (w - 8, 0)], 1),
        catmull_rom([(w - 8, 0), (w, 8), (w - 10, 0.45 * h), (w - 30, ridge)], 6),
        catmull_rom([(w - 30, ridge), (0.5 * w, 0.97 * h), (0, h), (-0.5 * w, 0.97 * h), (-w + 30, ridge)], 6),
        catmull_rom([(-w + 30, ridge), (-w + 10, 0.45 * h), (-w, 8), (-w + 8, 0)], 6)), -w, 0, w, h)
    side = clamp(polyline(
        [(-d + 8, 0), (d - 8, 0)],
        catmull_rom([(d - 8, 0), (d, 10), (0.8 * d, 0.5 * h), (0.35 * d, 0.92 * h), (0, h)], 6),
        catmull_rom([(0, h), (-0.35 * d, 0.92 * h), (-0.8 * d, 0.5 * h), (-d, 10), (-d + 8, 0)], 6)), -d, 0, d, h)
    rr = rng.uniform(15, 35)
    f = [stroke("f-sil", "silhouette", front, closed=True),
         stroke("f-opening", "border", catmull_rom([(w - 30, ridge), (0.5 * w, 0.97 * h), (0, h), (-0.5 * w, 0.97 * h), (-w + 30, ridge)], 6)),
         stroke("f-seam-left", "seam", catmull_rom([(-0.7 * w, 0.97 * h), (-0.72 * w, 0.45 * h), (-0.74 * w, 0)], 6)),
         stroke("f-seam-right", "seam", catmull_rom([(0.7 * w, 0.97 * h), (0.72 * w, 0.45 * h), (0.74 * w, 0)], 6))]
    return views(f, [stroke("s-sil", "silhouette", side, closed=True)],
                 [stroke("t-sil", "silhouette", rounded_rect(-w, -d, w, d, rr, rr), closed=True)])


def backpack(rng):
    w, h, d = rng.uniform(130, 170), rng.uniform(380, 460), rng.uniform(70, 110)
    rt = rng.uniform(0.4, 0.9) * w
    front = rounded_rect(-w, 0, w, h, rng.uniform(10, 40), rt)
    side = polyline([(-d, 0), (d - 20, 0)],
                    clamp(catmull_rom([(d - 20, 0), (d, 40), (d, 0.6 * h), (0.4 * d, 0.95 * h), (-d, h)], 6), -d, 0, d, h),
                    [(-d, h), (-d, 0)])
    inset_front = inset(front[len(front) // 2:], rng.uniform(10, 20), (0, h / 2))
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-bottom", "border", [(-w + 20, 0), (w - 20, 0)])]
    if rng.random() < 0.5:
        f.append(stroke("f-panel-seam", "seam", [(-w + 15, 0), (-w + 15, 0.7 * h), (w - 15, 0.7 * h), (w - 15, 0)]))
    return views(f, [stroke("s-sil", "silhouette", side, closed=True)],
                 [stroke("t-sil", "silhouette", rounded_rect(-w, -d, w, d, 15, 15), closed=True)] if rng.random() < 0.5 else None)


def clutch(rng):
    w, h, d = rng.uniform(110, 160), rng.uniform(80, 130), rng.uniform(12, 25)
    front = rounded_rect(-w, 0, w, h, rng.uniform(5, 25), rng.uniform(0, 15))
    side = polyline(catmull_rom([(0, 0), (d, 0.2 * h), (d, 0.75 * h), (0.3 * d, h), (-0.3 * d, h), (-d, 0.75 * h), (-d, 0.2 * h), (0, 0)], 6))
    side = clamp(side, -d, 0, d, h)
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-zip", "border", [(-w + 10, h), (w - 10, h)])]
    return views(f, [stroke("s-sil", "silhouette", side, closed=True)])


def pouch(rng):
    w, h, d = rng.uniform(90, 130), rng.uniform(110, 160), rng.uniform(25, 45)
    rim = catmull_rom([(-w, h), (-w + 4, 0.5 * h), (-0.7 * w, 0.15 * h), (-0.35 * w, 0.02 * h), (0, 0), (0.35 * w, 0.02 * h),
                       (0.7 * w, 0.15 * h), (w - 4, 0.5 * h), (w, h)], 5)
    front = clamp(polyline([(w, h), (-w, h)], rim), -w, 0, w, h)
    side = clamp(polyline([(8, h), (-8, h)], catmull_rom([(-8, h), (-d, 0.6 * h), (-0.75 * d, 0.1 * h), (0, 0), (0.75 * d, 0.1 * h), (d, 0.6 * h), (8, h)], 5)),
                 -d, 0, d, h)
    fl = rng.uniform(0.55, 0.75) * h
    f = [stroke("f-sil", "silhouette", front, closed=True),
         stroke("f-opening", "border", [(-w, h), (w, h)], pair="s-opening"),
         stroke("f-flap-seam", "seam", catmull_rom([(-0.7 * w, h), (-0.72 * w, fl), (0, fl - 12), (0.72 * w, fl), (0.7 * w, h)], 6))]
    return views(f, [stroke("s-sil", "silhouette", side, closed=True), stroke("s-opening", "border", [(-8, h), (8, h)], pair="f-opening")],
                 [stroke("t-sil", "silhouette", ellipse(w, d), closed=True)])


def dome_cap(rng):
    r, h = rng.uniform(85, 105), rng.uniform(70, 110)
    dd = rng.uniform(0.95, 1.15) * r
    front = polyline([(-r, 0), (r, 0)], [(r * math.cos(a), h * math.sin(a)) for a in [math.pi * k / 40 for k in range(1, 40)]])
    side = polyline([(-dd, 0), (dd, 0)], [(dd * math.cos(a), h * math.sin(a)) for a in [math.pi * k / 40 for k in range(1, 40)]])
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-band", "border", [(-r, 0), (r, 0)], pair="s-band"),
         stroke("f-gore", "seam", [(0, h), (0, 0)])]
    s = [stroke("s-sil", "silhouette", side, closed=True), stroke("s-band", "border", [(-dd, 0), (dd, 0)], pair="f-band")]
    if rng.random() < 0.6:
        s.append(stroke("s-gore", "seam", [(0, h), (0, 0)]))
    return views(f, s, [stroke("t-sil", "silhouette", ellipse(r, dd), closed=True)] if rng.random() < 0.7 else None)


def phrygian_cap(rng):
    r, h = rng.uniform(85, 100), rng.uniform(140, 190)
    lean = rng.uniform(40, 70)
    front = polyline([(-r, 0), (r, 0)], catmull_rom([(r, 0), (0.9 * r, 0.5 * h), (0.4 * r, 0.9 * h), (0, h), (-0.4 * r, 0.9 * h), (-0.9 * r, 0.5 * h), (-r, 0)], 6))
    front = clamp(front, -r, 0, r, h)
    d = r
    side = polyline([(-d, 0), (d, 0)], catmull_rom([(d, 0), (0.9 * d, 0.55 * h), (0.2 * d, 0.85 * h), (-0.5 * d, h), (-d - 0 * lean, 0.8 * h), (-0.6 * d, 0.6 * h), (-d, 0)], 6))
    side = clamp(side, -d, 0, d, h)
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-band", "border", [(-r, 0), (r, 0)], pair="s-band"),
         stroke("f-seam", "seam", [(0, h), (0, 0)])]
    s = [stroke("s-sil", "silhouette", side, closed=True), stroke("s-band", "border", [(-d, 0), (d, 0)], pair="f-band")]
    return views(f, s)


# --- bags built from panels seamed along their outlines (seams along an outline) -------------


def u_gusset_tote(rng):
    """Front and back joined by a U gusset: the seam runs along the front outline's sides and bottom."""
    w, h, d = rng.uniform(130, 200), rng.uniform(220, 340), rng.uniform(40, 80)
    flare = rng.uniform(0, 30)
    front = trapezoid(w, w + flare, h, rng.uniform(0, 25))
    u = [(-w - flare, h)] + front[:-1]  # from the top left, down, across the bottom, up to the top right
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-top", "border", [(-w - flare, h), (w + flare, h)]),
         stroke("f-gusset", "seam", u)]
    return views(f, [stroke("s-sil", "silhouette", trapezoid(d, d, h, 0), closed=True)])


def end_gusset_doctor_bag(rng):
    """A body wrapping front, bottom and back, and two end gussets: a closed seam along the side outline."""
    w, h, d = rng.uniform(140, 190), rng.uniform(200, 260), rng.uniform(70, 95)
    taper = rng.uniform(0, 25)
    ridge = rng.uniform(0.85, 0.95) * h
    front = clamp(polyline(
        [(-w, 0), (w, 0)],
        catmull_rom([(w, 0), (w - 0.5 * taper, 0.5 * ridge), (w - taper, ridge)], 6),
        catmull_rom([(w - taper, ridge), (0.5 * w, 0.98 * h), (0, h), (-0.5 * w, 0.98 * h), (-w + taper, ridge)], 6),
        catmull_rom([(-w + taper, ridge), (-w + 0.5 * taper, 0.5 * ridge), (-w, 0)], 6)), -w, 0, w, h)
    side = clamp(polyline(
        [(-d + 8, 0), (d - 8, 0)],
        catmull_rom([(d - 8, 0), (d, 10), (0.8 * d, 0.5 * h), (0.35 * d, 0.92 * h), (0, h)], 6),
        catmull_rom([(0, h), (-0.35 * d, 0.92 * h), (-0.8 * d, 0.5 * h), (-d, 10), (-d + 8, 0)], 6)), -d, 0, d, h)
    f = [stroke("f-sil", "silhouette", front, closed=True),
         stroke("f-opening", "border", catmull_rom([(w - taper, ridge), (0.5 * w, 0.98 * h), (0, h), (-0.5 * w, 0.98 * h), (-w + taper, ridge)], 6))]
    return views(f, [stroke("s-sil", "silhouette", side, closed=True), stroke("s-gussets", "seam", side, closed=True)])


def duffel(rng):
    """A tube with two round ends (a closed seam along the circular side outline) and a zip along its top."""
    r, half = rng.uniform(90, 140), rng.uniform(180, 280)
    n = rng.choice([64, 96])
    circle = [(r * math.cos(2 * math.pi * k / n - math.pi / 2), r + r * math.sin(2 * math.pi * k / n - math.pi / 2)) for k in range(n)]
    f = [stroke("f-sil", "silhouette", [(-half, 0), (half, 0), (half, 2 * r), (-half, 2 * r)], closed=True),
         stroke("f-zip", "seam", [(-half, 2 * r), (half, 2 * r)])]
    return views(f, [stroke("s-sil", "silhouette", circle, closed=True), stroke("s-ends", "seam", circle, closed=True)])


def boxed_bottom_bag(rng):
    """A separate bottom, seamed along the bottom of the front and side outlines; the body opened by a
    seam down the front."""
    w, h, d = rng.uniform(120, 190), rng.uniform(180, 300), rng.uniform(50, 90)
    f = [stroke("f-sil", "silhouette", [(-w, 0), (w, 0), (w, h), (-w, h)], closed=True),
         stroke("f-top", "border", [(-w, h), (w, h)]),
         stroke("f-bottom", "seam", [(-w, 0), (w, 0)]),
         stroke("f-seam", "seam", [(0, h), (0, 0)])]
    s = [stroke("s-sil", "silhouette", [(-d, 0), (d, 0), (d, h), (-d, h)], closed=True),
         stroke("s-bottom", "seam", [(-d, 0), (d, 0)])]
    return views(f, s)


def flap_messenger(rng):
    """A U-gusset messenger whose front carries a flap: a seam from the top down and back up."""
    w, h, d = rng.uniform(150, 210), rng.uniform(180, 260), rng.uniform(35, 60)
    r = rng.uniform(0, 30)
    front = trapezoid(w, w, h, r)
    fl = rng.uniform(0.45, 0.7) * h
    f = [stroke("f-sil", "silhouette", front, closed=True), stroke("f-top", "border", [(-w, h), (w, h)]),
         stroke("f-gusset", "seam", [(-w, h)] + front[:-1]),
         stroke("f-flap", "seam", catmull_rom([(-0.8 * w, h), (-0.8 * w, fl + 15), (0, fl), (0.8 * w, fl + 15), (0.8 * w, h)], 6))]
    return views(f, [stroke("s-sil", "silhouette", trapezoid(d, d, h, 0), closed=True)])


FAMILIES = {
    "ankle-boot": lambda rng: boot(rng, "ankle"),
    "chelsea-boot": lambda rng: boot(rng, "chelsea"),
    "knee-high-boot": lambda rng: boot(rng, "knee-high"),
    "tote": tote,
    "bucket-bag": bucket,
    "messenger": messenger,
    "doctor-bag": doctor_bag,
    "backpack": backpack,
    "clutch": clutch,
    "pouch": pouch,
    "dome-cap": dome_cap,
    "phrygian-cap": phrygian_cap,
    "u-gusset-tote": u_gusset_tote,
    "end-gusset-doctor-bag": end_gusset_doctor_bag,
    "duffel": duffel,
    "boxed-bottom-bag": boxed_bottom_bag,
    "flap-messenger": flap_messenger,
}


# --- the hand-traced variant ------------------------------------------------------------------


def traced(design, rng):
    """Resampled every 0.5-2 mm with 0.1-0.5 mm of jitter; one view's silhouettes stretched so
    its extents disagree with the other views' by up to 1 mm."""
    out = json.loads(json.dumps(design))
    spacing, noise = rng.uniform(0.5, 2.0), rng.uniform(0.1, 0.5)
    stretched = rng.choice(list(out["views"].keys()))
    for view, content in out["views"].items():
        # Scaled about the origin by up to 0.5 %, and by no more than moves its farthest extent
        # 1 mm (the corpus's disagreement between views): 0.5 % moved a 465 mm boot's top 2.3 mm.
        reach = max((abs(c) for s in content["strokes"] if s["type"] == "silhouette" for p in s["points"] for c in p), default=1.0)
        grow = 1 + rng.uniform(-1, 1) * min(1 / 200.0, 1 / reach) if view == stretched else 1.0
        for s in content["strokes"]:
            pts = s["points"]
            loop = pts + [pts[0]] if s["closed"] else pts
            new = []
            for (u0, v0), (u1, v1) in zip(loop, loop[1:]):
                n = max(1, int(math.hypot(u1 - u0, v1 - v0) / spacing))
                for k in range(n):
                    t = k / n
                    new.append([u0 + t * (u1 - u0), v0 + t * (v1 - v0)])
            if not s["closed"]:
                new.append(list(loop[-1]))
            jittered = [[round(grow * (u + rng.gauss(0, noise / 2)), 3), round(grow * (v + rng.gauss(0, noise / 2)), 3)] for u, v in new]
            if not s["closed"]:  # a tracer lands its stroke ends where it aims
                jittered[0], jittered[-1] = [round(grow * new[0][0], 3), round(grow * new[0][1], 3)], [round(grow * new[-1][0], 3), round(grow * new[-1][1], 3)]
            s["points"] = jittered
    return out


def _along(points, closed):
    """Cumulative arclength of a polyline, and its total (with the closing segment when closed)."""
    loop = points + [points[0]] if closed else points
    acc = [0.0]
    for (u0, v0), (u1, v1) in zip(loop, loop[1:]):
        acc.append(acc[-1] + math.hypot(u1 - u0, v1 - v0))
    return loop, acc


def _resample(points, closed, spacing):
    loop, acc = _along(points, closed)
    total = acc[-1]
    n = max(2, int(total / spacing))
    out, j = [], 0
    for k in range(n if closed else n + 1):
        t = total * k / n
        while j + 1 < len(acc) - 1 and acc[j + 1] < t:
            j += 1
        seg = max(acc[j + 1] - acc[j], 1e-12)
        f = min(1.0, max(0.0, (t - acc[j]) / seg))
        (u0, v0), (u1, v1) = loop[j], loop[j + 1]
        out.append([u0 + f * (u1 - u0), v0 + f * (v1 - v0), t])
    return out, total


def habits_traced(design, rng):
    """A trace with a person's drawing habits, each drawn at random per design (issue 41): noise
    0.05-0.5 mm, spacing 0.3-3 mm, a slow wobble of the hand, stroke ends that overshoot or stop
    short, loops closed with an overlap or a gap, borders traced a few tenths inside or outside
    the outline, strokes drawn the other way round, repeated points."""
    out = json.loads(json.dumps(design))
    noise, spacing = rng.uniform(0.05, 0.5), rng.uniform(0.3, 3.0)
    # The wobble is the hand's, over the art it follows: a slow displacement field of the
    # canvas, the same for every stroke traced over one line of the art (a border traced along
    # the outline wobbles with it).
    wobble, wavelength = rng.uniform(0.0, 0.6), rng.uniform(40, 120)
    waves = [(rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)) for _ in range(2)]
    end_miss = rng.uniform(-2.0, 3.0)      # > 0: on past the end, < 0: short of it (open strokes)
    closing = rng.uniform(-4.0, 4.0)       # > 0: an overlap past the start, < 0: a gap (loops)
    border_side = rng.choice([-1, 1]) * rng.uniform(0.2, 0.6)
    reverse, repeat = rng.random() < 0.3, rng.uniform(0, 0.05)
    for content in out["views"].values():
        for s in content["strokes"]:
            pts, closed = s["points"], s["closed"]
            samples, _ = _resample(pts, closed, spacing)
            offset = border_side if s["type"] == "border" else 0.0
            new = []
            for i, (u, v, _) in enumerate(samples):
                a = samples[max(0, i - 1)]
                b = samples[min(len(samples) - 1, i + 1)]
                du, dv = b[0] - a[0], b[1] - a[1]
                norm = math.hypot(du, dv) or 1.0
                nu, nv = -dv / norm, du / norm
                wu, wv = (wobble * math.sin(2 * math.pi * (u * math.cos(a) + v * math.sin(a)) / wavelength + ph) for a, ph in waves)
                new.append([u + offset * nu + wu + rng.gauss(0, noise / 2), v + offset * nv + wv + rng.gauss(0, noise / 2)])
            if closed and len(new) > 3:  # lifted a little past the start, or a little before it
                if closing > 0:
                    k = max(1, int(closing / spacing))
                    new += [list(p) for p in new[1:k + 1]]
                else:
                    new = new[:max(3, len(new) - max(1, int(-closing / spacing)))]
            elif not closed and len(new) >= 2:  # the ends drawn on past, or short of, where they aim
                for end, nxt in ((0, 1), (-1, -2)):
                    eu, ev = new[end][0] - new[nxt][0], new[end][1] - new[nxt][1]
                    norm = math.hypot(eu, ev) or 1.0
                    new[end] = [new[end][0] + end_miss * eu / norm, new[end][1] + end_miss * ev / norm]
            if reverse:
                new.reverse()
            final = []
            for p in new:
                final.append([round(p[0], 3), round(p[1], 3)])
                if rng.random() < repeat:
                    final.append(list(final[-1]))
            s["points"] = final
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--per-family", type=int, default=9)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--habits", action="store_true",
                    help="the traced variant with drawing habits (habits_traced) instead of the plain trace")
    args = ap.parse_args()
    index = []
    for family, make in FAMILIES.items():
        os.makedirs(os.path.join(args.out, family), exist_ok=True)
        for k in range(args.per_family):
            rng = random.Random(f"{args.seed}-{family}-{k}")
            design = project(f"{family} {k}", make(rng))
            split = "validation" if k % 2 else "tuning"
            trace = habits_traced(design, rng) if args.habits else traced(design, rng)
            for variant, d in (("", design), ("-habits" if args.habits else "-traced", trace)):
                name = f"{family}-{k}{variant}"
                path = os.path.join(args.out, family, name + ".sfold")
                with open(path, "w") as f:
                    json.dump(d, f)
                index.append({"family": family, "name": name, "path": os.path.relpath(path, args.out), "split": split,
                              "traced": bool(variant)})
    with open(os.path.join(args.out, "index.json"), "w") as f:
        json.dump(index, f, indent=1)
    print(f"{len(index)} designs in {args.out}")


if __name__ == "__main__":
    main()
