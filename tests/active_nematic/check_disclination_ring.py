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
- the local normal velocities of the segments (disclination_segments.csv) over the same window:
  their radial parts integrate to the change of R (5%: a shrinking loop moves inward
  everywhere at dR/dt), they are uniform around the loop (the spread of the radial part below
  15% of its mean at the median detection), and their z parts equal the centroid's velocity
  (to --z-tolerance, default 1%, of the largest speed: the drift along z is the discretisation's,
  as the loop's field is not symmetric in z - 1/4, and varies around the loop on a non-uniform mesh);
- with --same-as OTHER_RUN: every row of disclination_lines.csv and disclination_segments.csv
  equals OTHER_RUN's to 1e-8;
- on an adaptive mesh: with --finest-level L, the line's cells are at level L at every detection
  after the first adaptation ('Min level at defects'); with --collapse-like OTHER_RUN --tolerance r,
  the loop collapses within r (relative) of OTHER_RUN's time. Local velocities right after a mesh
  change compare piercings of two meshes and are left out.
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
p.add_argument("--finest-level", type=int)
p.add_argument("--collapse-like")
p.add_argument("--tolerance", type=float, default=0.05)
p.add_argument("--z-tolerance", type=float, default=0.01)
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
# Local normal velocities, per detection in the window.
segments = list(csv.DictReader(open(f"{a.run}/disclination_segments.csv")))
by_step = {}
for r in segments:
    by_step.setdefault(r["step"], []).append(r)
radial_means, spreads, z_misfit, speeds = [], [], 0.0, 0.0
steps = [r["step"] for r in rows]
# Rows of the statistics where the mesh has just changed (none on a uniform mesh).
adapted = [i for i in range(1, len(stats)) if stats[i].get("Cells") != stats[i - 1].get("Cells")]
mesh_changed_steps = {stats[i]["Step"] for i in adapted}
kept = [k for k in np.nonzero(window)[0] if k > 0 and steps[k] not in mesh_changed_steps]
for k in kept:
    S = by_step.get(steps[k], [])
    x = np.array([[float(r[c]) for c in "xyz"] for r in S])
    v = np.array([[float(r["v" + c]) for c in "xyz"] for r in S])
    centre = np.array([float(rows[k][c]) for c in "xyz"])
    rho = x[:, :2] - centre[:2]
    radial = np.sum(v[:, :2] * rho, axis=1) / np.linalg.norm(rho, axis=1)
    radial_means.append(radial.mean())
    spreads.append(radial.std() / abs(radial.mean()))
    z_misfit = max(z_misfit, float(np.max(np.abs(v[:, 2] - float(rows[k]["vz"])))))
    speeds = max(speeds, float(np.max(np.linalg.norm(v, axis=1))))
integrated = float(np.sum(np.array(radial_means) * (t[kept] - t[np.array(kept) - 1])))
change = float(np.sum(R[kept] - R[np.array(kept) - 1]))
spread = float(np.median(spreads))
print(f"local normal velocities over {len(kept)} detections: radial parts integrate to {integrated:.4g} against "
      f"the change of R {change:.4g}; median spread {spread:.3f} of the mean; z parts within {z_misfit:.3g} of "
      f"the centroid's (largest speed {speeds:.3g})")
if abs(integrated - change) > 0.05 * abs(change):
    failures.append(f"the radial velocities integrate to {integrated:.4g}, R changed by {change:.4g}")
if spread > 0.15:
    failures.append(f"the radial velocity varies around the loop by {spread:.3f} of its mean")
if z_misfit > a.z_tolerance * speeds:
    failures.append(f"the z velocities differ from the centroid's by {z_misfit:.3g}")
if a.finest_level is not None:
    levels = [int(float(s["Min level at defects"])) for s in stats[adapted[0]:] if int(float(s["Disclination lines"])) > 0] \
        if adapted else []
    print(f"line cells at levels {sorted(set(levels))} after the first adaptation (step {stats[adapted[0]]['Step'] if adapted else '-'}); "
          f"cells {stats[0]['Cells']} -> {max(int(float(s['Cells'])) for s in stats)} (largest)")
    if not levels or any(level != a.finest_level for level in levels):
        failures.append(f"the line's cells are not all at level {a.finest_level}: {sorted(set(levels))}")
if a.collapse_like:
    other = list(csv.DictReader(open(f"{a.collapse_like}/statistics.csv")))
    t_other = next(float(s["Time"]) for s in other if int(float(s["Disclination lines"])) == 0)
    print(f"collapse at t = {t_collapse:g} against {t_other:g} in {a.collapse_like}: relative "
          f"{abs(t_collapse - t_other) / t_other:.3f} (allowed {a.tolerance})")
    if not abs(t_collapse - t_other) <= a.tolerance * t_other:
        failures.append(f"collapse at {t_collapse:g}, {t_other:g} in {a.collapse_like}")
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
    other = list(csv.DictReader(open(f"{a.same_as}/disclination_segments.csv")))
    if len(other) != len(segments) or any(x["step"] != y["step"] or x["line"] != y["line"]
                                          for x, y in zip(segments, other)):
        failures.append(f"{len(segments)} segment rows against {len(other)} of {a.same_as}")
    else:
        worst = max(abs(float(x[k]) - float(y[k])) for x, y in zip(segments, other)
                    for k in ["x", "y", "z", "vx", "vy", "vz"])
        print(f"segments: largest difference from {a.same_as}: {worst:.3g}")
        if worst > 1e-8:
            failures.append(f"the segments differ from {a.same_as} by {worst:.3g} > 1e-8")
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
