#!/usr/bin/env python3
"""Reads a run's cutting outputs with libraries sketchfold does not write: patterns.dxf with
ezdxf, cutting.svg with xml.etree. Prints one JSON object for test_cutting_outputs."""
import json
import sys
import xml.etree.ElementTree as ET

import ezdxf

out = sys.argv[1]
doc = ezdxf.readfile(out + "/patterns.dxf")
blocks = {}
for block in doc.blocks:
    if not block.name.startswith("PIECE_"):
        continue
    b = {"closed_cut": 0, "cut_vertices": 0, "sew": 0, "sew_vertices": 0, "notches": 0, "grain": 0, "folds": 0, "texts": []}
    for e in block:
        layer = e.dxf.layer
        if e.dxftype() == "POLYLINE":
            points = list(e.points())
            if layer == "1" and e.is_closed:
                b["closed_cut"] += 1
                b["cut_vertices"] = len(points)
            elif layer == "14":
                b["sew"] += 1
                b["sew_vertices"] = len(points)
            elif layer == "4":
                b["notches"] += 1
            elif layer == "8":
                b["folds"] += 1
        elif e.dxftype() == "LINE" and layer == "7":
            b["grain"] += 1
        elif e.dxftype() == "TEXT" and layer == "1":
            b["texts"].append(e.dxf.text)
    blocks[block.name] = b
inserts = [e.dxf.name for e in doc.modelspace() if e.dxftype() == "INSERT"]
layers = sorted(layer.dxf.name for layer in doc.layers)

svg = ET.parse(out + "/cutting.svg").getroot()
ns = "{http://www.w3.org/2000/svg}"
paths = [p.get("class") for p in svg.iter(ns + "path")]
texts = [t.text for t in svg.iter(ns + "text")]
print(json.dumps({"blocks": blocks, "inserts": inserts, "layers": layers,
                  "svg": {"width": svg.get("width"), "height": svg.get("height"), "viewBox": svg.get("viewBox"),
                          "classes": {c: paths.count(c) for c in set(paths)}, "texts": texts}}))
