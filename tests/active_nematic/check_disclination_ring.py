#!/usr/bin/python3
"""Checks a collapsing disclination loop (disclination_ring.prm) against its geometry and the
line-tension estimate.

  check_disclination_ring.py RUN --piercings N --r0 R0 --c-min A --c-max B

- the first detection has exactly N piercings (from the geometry) in one line;
- the loop stays one line until it has collapsed (no line left at the end);
- its centroid stays on the axis x = y = 0 (the field and the mesh are symmetric under
  (x, y) -> (-x, -y)), to 1e-9;
- R^2 falls linearly: fitted over R in [0.45 R0, 0.95 R0], the slope is -2 L1 Gamma c with c in
  [A, B] (R dR/dt = -L1 Gamma (1 + 1/ln(R/a))), and the fit's residuals are below 5% of R0^2;
- the reported radius rate is the difference quotient of the radii (matched lines);
- with --same-as OTHER_RUN: every row of disclination_lines.csv equals OTHER_RUN's to 1e-8.
"""
import argparse
import csv
import json
import sys

import numpy as np

p = argparse.ArgumentParser()
p.add_argument("run")
p.add_argument("--piercings", type=int, required=True)
p.add_argument("--r0", type=float, required=True)
p.add_argument("--c-min", type=float, required=True)
p.add_argument("--c-max", type=float, required=True)
p.add_argument("--same-as")
a = p.parse_args()

raw = json.load(open(f"{a.run}/parameters.json"))
physics = raw["Active nematic"]["Physics"]
mobility = float(physics["Gamma"]["value"]) * float(physics["L1"]["value"])
rows = list(csv.DictReader(open(f"{a.run}/disclination_lines.csv")))
stats = list(csv.DictReader(open(f"{a.run}/statistics.csv")))
failures = []
first = [r for r in rows if r["step"] == rows[0]["step"]]
if len(first) != 1 or int(first[0]["piercings"]) != a.piercings:
    failures.append(f"first detection: {len(first)} lines, {[r['piercings'] for r in first]} piercings "
                    f"({a.piercings} in 1 line expected)")
lines_per_row = [int(float(s["Disclination lines"])) for s in stats]
collapse = next((k for k, n in enumerate(lines_per_row) if n == 0), None)
if collapse is None:
    failures.append("the loop did not collapse")
elif any(n != 1 for n in lines_per_row[:collapse]):
    failures.append(f"line counts before the collapse: {sorted(set(lines_per_row[:collapse]))} (1 expected)")
t = np.array([float(r["time"]) for r in rows])
R = np.array([float(r["radius"]) for r in rows])
off_axis = max(max(abs(float(r["x"])), abs(float(r["y"]))) for r in rows)
if off_axis > 1e-9:
    failures.append(f"the centroid left the axis by {off_axis:.3g}")
rates = np.array([float(r["radius_rate"]) for r in rows])
quotients = np.diff(R) / np.diff(t)
if np.max(np.abs(rates[1:] - quotients)) > 1e-8 * max(1.0, np.max(np.abs(quotients))):
    failures.append("the radius rate is not the difference quotient of the radii")
window = (R >= 0.45 * a.r0) & (R <= 0.95 * a.r0)
slope, intercept = np.polyfit(t[window], R[window] ** 2, 1)
misfit = float(np.max(np.abs(R[window] ** 2 - (slope * t[window] + intercept))))
c = -slope / (2 * mobility)
t_collapse = float(stats[collapse]["Time"]) if collapse is not None else float("nan")
print(f"{a.run}: {first[0]['piercings'] if first else 0} piercings at first; collapse at t = {t_collapse:g} "
      f"(R0^2/(2 L1 Gamma) = {a.r0 ** 2 / (2 * mobility):g}); R^2 slope {slope:.5g} over {window.sum()} "
      f"detections: c = {c:.4f} (allowed [{a.c_min}, {a.c_max}]); largest misfit {misfit:.3g}; "
      f"centroid off the axis by at most {off_axis:.2g}; largest |v_z| {max(abs(float(r['vz'])) for r in rows):.3g}")
if not a.c_min <= c <= a.c_max:
    failures.append(f"c = {c:.4f} outside [{a.c_min}, {a.c_max}]")
if misfit > 0.05 * a.r0 ** 2:
    failures.append(f"R^2 is not linear in t: misfit {misfit:.3g} > {0.05 * a.r0 ** 2:.3g}")
if a.same_as:
    other = list(csv.DictReader(open(f"{a.same_as}/disclination_lines.csv")))
    if len(other) != len(rows) or any(x["step"] != y["step"] or x["piercings"] != y["piercings"]
                                      for x, y in zip(rows, other)):
        failures.append(f"{len(rows)} rows against {len(other)} of {a.same_as}, or different steps or piercings")
    else:
        columns = ["time", "x", "y", "z", "radius", "vx", "vy", "vz", "radius_rate"]
        worst = max(abs(float(x[k]) - float(y[k])) for x, y in zip(rows, other) for k in columns)
        print(f"largest difference from {a.same_as}: {worst:.3g}")
        if worst > 1e-8:
            failures.append(f"differs from {a.same_as} by {worst:.3g} > 1e-8")
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
