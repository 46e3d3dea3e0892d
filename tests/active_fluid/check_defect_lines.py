#!/usr/bin/python3
"""Asserts properties of the defects a run wrote with the output field 'defects'.

  check_defect_lines.py RUN_DIR [--frame N] [--lines N] [--closed N] [--pieces N]
                        [--length L --tolerance T]
  check_defect_lines.py RUN_DIR [--frame N] --points "x y charge, ..." --within D

3D (defects/defects-N.vtp):
--lines: number of lines; --closed: how many of them are loops; --pieces: number of
polylines (a line crossing a periodic boundary continues in a new piece);
--length: total length of the lines within --tolerance (absolute).
2D (defects/defects-N.txt): exactly the listed point defects, each found within
distance D of its position with its charge.
"""
import argparse
import math
import pathlib
import sys
import xml.etree.ElementTree as ET

parser = argparse.ArgumentParser()
parser.add_argument("run")
parser.add_argument("--frame", type=int, default=0)
parser.add_argument("--lines", type=int)
parser.add_argument("--closed", type=int)
parser.add_argument("--pieces", type=int)
parser.add_argument("--length", type=float)
parser.add_argument("--tolerance", type=float, default=1e-12)
parser.add_argument("--points")
parser.add_argument("--within", type=float)
a = parser.parse_args()

if a.points is not None:
    file = pathlib.Path(a.run) / "defects" / f"defects-{a.frame:05d}.txt"
    found = [[float(v) for v in line.split()] for line in open(file) if line.strip() and not line.startswith("#")]
    expected = [[float(v) for v in p.split()] for p in a.points.split(",")]
    print(f"{file}: {found}")
    failures = [] if len(found) == len(expected) else [f"{len(found)} defects, expected {len(expected)}"]
    for x, y, charge in expected:
        if not any(math.dist((x, y), f[:2]) <= a.within and f[2] == charge for f in found):
            failures.append(f"no defect of charge {charge:+g} within {a.within} of ({x}, {y})")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)

file = pathlib.Path(a.run) / "defects" / f"defects-{a.frame:05d}.vtp"
piece = ET.parse(file).getroot().find("PolyData/Piece")
arrays = {d.get("Name"): d.text.split() for d in piece.iter("DataArray") if d.get("Name")}
points = [float(v) for v in piece.find("Points/DataArray").text.split()]
points = [points[i:i + 3] for i in range(0, len(points), 3)]
connectivity = [int(v) for v in arrays["connectivity"]]
offsets = [int(v) for v in arrays["offsets"]]
line_of_piece = [int(v) for v in arrays["line"]]
closed_of_piece = [int(v) for v in arrays["closed"]]
length_of_piece = [float(v) for v in arrays["line_length"]]

# The per-line length must equal the length of its polylines (the writer's own sum).
polyline_length = {}
start = 0
for k, end in enumerate(offsets):
    ids = connectivity[start:end]
    polyline_length[line_of_piece[k]] = polyline_length.get(line_of_piece[k], 0.0) + sum(
        math.dist(points[i], points[j]) for i, j in zip(ids, ids[1:]))
    start = end
lines = sorted(set(line_of_piece))
length = {l: length_of_piece[line_of_piece.index(l)] for l in lines}
closed = sum(closed_of_piece[line_of_piece.index(l)] for l in lines)
total = sum(length.values())
print(f"{file}: {len(lines)} lines ({closed} closed), {len(offsets)} pieces, total length {total:.12g}, "
      f"per line {[round(length[l], 9) for l in lines]}")
failures = []
for l in lines:
    if abs(polyline_length[l] - length[l]) > 1e-9 * max(1.0, length[l]):
        failures.append(f"line {l}: stated length {length[l]} but its polylines measure {polyline_length[l]}")
if a.lines is not None and len(lines) != a.lines:
    failures.append(f"{len(lines)} lines, expected {a.lines}")
if a.closed is not None and closed != a.closed:
    failures.append(f"{closed} closed lines, expected {a.closed}")
if a.pieces is not None and len(offsets) != a.pieces:
    failures.append(f"{len(offsets)} pieces, expected {a.pieces}")
if a.length is not None and abs(total - a.length) > a.tolerance:
    failures.append(f"total length {total} differs from {a.length} by {abs(total - a.length):.3g} > {a.tolerance}")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
