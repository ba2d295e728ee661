#!/usr/bin/env python3
"""Runs sketchfold-cli on the generated corpus (make_corpus.py) and prints, per family, what
happened: designs, clean runs (exit 0, every constraint met, no warning but the patterns'
fidelity ones: pattern-distorted, seam-sides-differ, pattern-overlaps), pieces within tolerance,
warnings and errors by code, median and worst time, median and worst area error; then the
tuning and validation halves and the clean and traced variants apart.

    bench_corpus.py CLI [--out DIR] [--subset N] [--check] [--jobs J] [--seed S --per-family K] [--habits]

--subset N runs N designs drawn by a fixed seed from the whole corpus (CI: 20). --seed and
--per-family generate another corpus (make_corpus.py's; another seed is a second held-aside set). --check fails (exit 1)
when a run crashes, hangs past 60 s or exits 1, when an exit 2 has no error, when a message
names a stroke the design does not have, or when an error or a constraint-not-met warning names
none of its strokes.
"""
import argparse
import collections
import concurrent.futures
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TIMEOUT_S = 60


def run_one(cli, corpus, item, out_root):
    design = os.path.join(corpus, item["path"])
    out = os.path.join(out_root, item["name"])
    t0 = time.monotonic()
    try:
        p = subprocess.run([cli, "run", design, "-o", out, "--quiet"], capture_output=True, timeout=TIMEOUT_S)
        status = p.returncode
    except subprocess.TimeoutExpired:
        status = "timeout"
    seconds = time.monotonic() - t0
    report = None
    try:
        with open(os.path.join(out, "report.json")) as f:
            report = json.load(f)
    except (OSError, ValueError):
        pass
    with open(design) as f:
        ids = {s["id"] for v in json.load(f)["views"].values() for s in v["strokes"]}
    return dict(item, status=status, seconds=seconds, report=report, ids=ids)


def problems(r):
    """What --check holds against a run."""
    out = []
    if r["status"] not in (0, 2):
        out.append(f"exit {r['status']}")
    rep = r["report"]
    if rep is None:
        return out + ["no report.json"]
    if r["status"] == 2 and not rep.get("errors"):
        out.append("exit 2 without an error")
    for d in rep.get("errors", []) + rep.get("warnings", []):
        if "stroke" in d and d["stroke"] not in r["ids"]:
            out.append(f"{d['code']} names '{d['stroke']}', not a stroke of the design")
    # A design that fails says which stroke to change (issue 21): every error, and every
    # constraint-not-met warning, names one of its strokes, in its message as well.
    for d in rep.get("errors", []) + [w for w in rep.get("warnings", []) if w["code"] == "constraint-not-met"]:
        if d.get("stroke") not in r["ids"] or f"'{d['stroke']}'" not in d["message"]:
            out.append(f"{d['code']} names no stroke of the design: {d['message'][:120]}")
    return out


# The patterns' fidelity (issue 20), reported apart from whether the sketch was modelled.
FIDELITY_WARNINGS = ("pattern-distorted", "seam-sides-differ", "pattern-overlaps")


def clean(r):
    rep = r["report"]
    return (r["status"] == 0 and rep is not None and
            all(w["code"] in FIDELITY_WARNINGS for w in rep.get("warnings", [])))


def pieces_within_tolerance(rep):
    """(pieces, pieces within tolerance): |area error| <= 1 %, edge p95 <= 2 %, no flip or
    overlap, and every seam's two sides within 0.2 mm."""
    patterns = rep.get("patterns", [])
    seams_ok = all(abs(s["length_a_mm"] - s["length_b_mm"]) <= 0.2 for s in rep.get("seams", []))
    within = sum(1 for p in patterns if seams_ok and abs(p["area_error"]) <= 0.01 and p["edge_length_error"]["p95"] <= 0.02
                 and not p.get("flipped_triangles") and not p.get("self_overlap"))
    return len(patterns), within


def table(rows, key):
    groups = collections.OrderedDict()
    for r in rows:
        groups.setdefault(key(r), []).append(r)
    lines = ["| group | designs | clean | pieces in tolerance | warnings | errors | median s | worst s | median area % | worst area % |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name, rs in groups.items():
        warnings, errors = collections.Counter(), collections.Counter()
        areas = []
        pieces = within = 0
        for r in rs:
            rep = r["report"] or {}
            n, w = pieces_within_tolerance(rep)
            pieces, within = pieces + n, within + w
            warnings.update(w["code"] for w in rep.get("warnings", []))
            errors.update(e["code"] for e in rep.get("errors", []))
            if r["status"] not in (0, 2):
                errors[f"exit-{r['status']}"] += 1
            if rep.get("fidelity"):
                areas.append(100 * rep["fidelity"]["worst_area_error"])
        times = [r["seconds"] for r in rs]
        fmt = lambda c: ", ".join(f"{k} {v}" for k, v in c.most_common()) or "-"
        lines.append(f"| {name} | {len(rs)} | {sum(clean(r) for r in rs)} | {within} of {pieces} | {fmt(warnings)} | {fmt(errors)} | "
                     f"{statistics.median(times):.1f} | {max(times):.1f} | "
                     f"{statistics.median(areas) if areas else float('nan'):.1f} | {max(areas) if areas else float('nan'):.1f} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cli")
    ap.add_argument("--out")
    ap.add_argument("--subset", type=int, default=0)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int)
    ap.add_argument("--per-family", type=int)
    ap.add_argument("--habits", action="store_true", help="traced variants with drawing habits (make_corpus.py --habits)")
    args = ap.parse_args()
    work = args.out or tempfile.mkdtemp(prefix="sketchfold-corpus-")
    corpus = os.path.join(work, "designs")
    generate = [sys.executable, os.path.join(HERE, "make_corpus.py"), corpus]
    for flag, value in (("--seed", args.seed), ("--per-family", args.per_family)):
        if value is not None:
            generate += [flag, str(value)]
    if args.habits:
        generate.append("--habits")
    subprocess.run(generate, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(corpus, "index.json")) as f:
        index = json.load(f)
    if args.subset:
        index = sorted(random.Random(0).sample(index, min(args.subset, len(index))), key=lambda i: i["name"])
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(lambda item: run_one(args.cli, corpus, item, os.path.join(work, "runs")), index))
    print(f"{len(rows)} designs, {sum(clean(r) for r in rows)} clean\n")
    print(table(rows, lambda r: r["family"]))
    print()
    print(table(rows, lambda r: r["split"] + (", traced" if r["traced"] else ", clean")))
    # A trace models as the design it was traced from: the same number of panels.
    panels = {r["name"]: (r["report"] or {}).get("mesh", {}).get("panels") for r in rows}
    pairs = [(r["name"], t) for r in rows if not r["traced"] for t in (r["name"] + "-traced", r["name"] + "-habits") if t in panels]
    differ = [(c, t) for c, t in pairs if panels[c] != panels[t]]
    print(f"\npanel counts of the traced and the drawn variant differ in {len(differ)} of {len(pairs)} pairs" +
          "".join(f"\n  {t}: {panels[t]} panels, drawn {panels[c]}" for c, t in differ))
    failed = [(r["name"], p) for r in rows for p in problems(r)]
    for name, p in failed:
        print(f"{name}: {p}")
    if args.check and failed:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
