#!/usr/bin/python3
"""Checks the disclination piercings of a 3D nematic run (defects.csv: step,time,x,y,z) at its
first recorded step against known straight lines.

  check_disclinations.py RUN --cells N [--line X0 Y0 AX] ... [--exact-count M] --lines L [--periodic-z]
                         [--within F]

Each line runs through (X0 + AX z, Y0, z). On a box of N^3 cells of the unit cube:
- every piercing lies within F h of one of the lines (h = 1/N; default F = 1/sqrt(2), the
  farthest a point of a pierced face can be; the piercing point, the degeneracy of Q's largest
  eigenvalue on the face, comes much closer);
- each line pierces exactly one z-normal face at every level z = k/N, k = 0..N (with
  --periodic-z, k = 0..N-1: the faces z = 0 and z = 1 are one face, counted on either side);
- with --exact-count, the number of piercings is M (0 for a field without lines);
- the piercings join into L connected lines ('Disclination lines').
"""
import argparse
import csv
import math
import sys

p = argparse.ArgumentParser()
p.add_argument("run")
p.add_argument("--cells", type=int, required=True)
p.add_argument("--line", type=float, nargs=3, action="append", default=[], metavar=("X0", "Y0", "AX"))
p.add_argument("--exact-count", type=int)
p.add_argument("--lines", type=int, required=True)
p.add_argument("--periodic-z", action="store_true")
p.add_argument("--within", type=float, default=1 / math.sqrt(2))
a = p.parse_args()

rows = list(csv.DictReader(open(f"{a.run}/defects.csv")))
stats = list(csv.DictReader(open(f"{a.run}/statistics.csv")))
first = stats[0]["Step"]
points = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows if r["step"] == first]
if a.periodic_z:  # the face z = 1 is the face z = 0
    points = [(x, y, 0.0 if abs(z - 1) < 1e-9 else z) for x, y, z in points]
h = 1 / a.cells
failures = []
if int(float(stats[0]["Disclination piercings"])) != len(points):
    failures.append(f"'Disclination piercings' {stats[0]['Disclination piercings']} but {len(points)} rows")


def distance(point, line):
    """Distance from the point to the line (X0 + AX z, Y0, z)."""
    x0, y0, ax = line
    d = (ax, 0.0, 1.0)
    norm = math.sqrt(ax * ax + 1)
    r = (point[0] - x0, point[1] - y0, point[2])
    along = sum(ri * di for ri, di in zip(r, d)) / norm
    return math.sqrt(max(sum(ri * ri for ri in r) - along * along, 0.0))


largest = 0.0
for pt in points:
    nearest = min((distance(pt, line) for line in a.line), default=math.inf)
    largest = max(largest, nearest)
    if nearest > a.within * h * (1 + 1e-9):
        failures.append(f"piercing at {pt} is {nearest:.4g} from every line (allowed {a.within * h:.4g})")
for line in a.line:
    for k in range(a.cells if a.periodic_z else a.cells + 1):
        z = k * h
        on_level = [pt for pt in points if abs(pt[2] - z) < 1e-9 and distance(pt, line) <= h / math.sqrt(2) * 1.000001]
        if len(on_level) != 1:
            failures.append(f"line {line}: {len(on_level)} piercings on the level z = {z:g} (1 expected)")
if int(float(stats[0]["Disclination lines"])) != a.lines:
    failures.append(f"{stats[0]['Disclination lines']} connected lines, {a.lines} expected")
if a.exact_count is not None and len(points) != a.exact_count:
    failures.append(f"{len(points)} piercings, {a.exact_count} expected")
print(f"{len(points)} piercings in {stats[0]['Disclination lines']} connected lines at step {first}; "
      f"lines {a.line}; h = {h:g}; largest distance of a piercing from its line "
      f"{largest if points else 0:.3g} = {(largest if points else 0) / h:.3g} h")
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
