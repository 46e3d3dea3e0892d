#!/usr/bin/env python3
"""Summary of stiff_e2.sh. Per run (directories L<level>_<integrator>_<tolerance>):
the time error of the final mode amplitude against the reference run of its
level, the total error against the exact A1 solution eps exp(sigma t), wall
time, steps and rejected steps (summary.csv). Then, per level and explicit
run, each IMEX integrator's wall time at the same time error (log-log
interpolation between its runs) and the speed-up (speedup.csv)."""
import glob
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
sys.path.insert(0, os.path.join(here, "..", "..", "tests", "active_fluid"))
from topofem_statistics import read_statistics  # noqa: E402
from check_active_fluid import bulk_rate, parameters  # noqa: E402

EPSILON = 1e-4  # the initial angle amplitude of tests/active_fluid/a1_oblique.prm

out = sys.argv[1]
runs = {}
for run in sorted(glob.glob(os.path.join(out, "L*_*_*"))):
    level, integrator, tolerance = os.path.basename(run).split("_")
    runs[(int(level[1:]), integrator, float(tolerance))] = run
reference_final = {level: read_statistics(os.path.join(run, "statistics"))["Mode amplitude"][-1]
                   for (level, integrator, _), run in runs.items() if integrator == "reference"}
rows = []
for (level, integrator, tolerance), run in sorted(runs.items()):
    if integrator == "reference":
        continue
    s = read_statistics(os.path.join(run, "statistics"))
    final = s["Mode amplitude"][-1]
    exact = EPSILON * math.exp(bulk_rate(parameters(run)) * s["Time"][-1])
    rows.append(dict(level=level, integrator=integrator, tolerance=tolerance,
                     time_error=abs(final / reference_final[level] - 1), error=abs(final / exact - 1),
                     wall=s["Wall time"][-1], steps=len(s["Time"]) - 1, rejected=int(s["Rejected steps"][-1])))
columns = ["level", "integrator", "tolerance", "time_error", "error", "wall", "steps", "rejected"]
with open(os.path.join(out, "summary.csv"), "w") as f:
    f.write(",".join(columns) + "\n")
    for r in rows:
        f.write(",".join(str(r[c]) for c in columns) + "\n")
        print(f"level {r['level']} {r['integrator']:8s} tol {r['tolerance']:.0e}: time error {r['time_error']:.2e}, "
              f"total error {r['error']:.2e}, wall {r['wall']:.2f} s, {r['steps']} steps ({r['rejected']} rejected)")

print("\nat the explicit runs' time errors:")
with open(os.path.join(out, "speedup.csv"), "w") as f:
    f.write("level,explicit,explicit_tolerance,time_error,explicit_wall,integrator,wall,speed_up\n")
    for explicit in (r for r in rows if r["integrator"].startswith("explicit")):
        for integrator in ("bdf2", "bdf3"):
            sweep = sorted((r for r in rows if r["integrator"] == integrator and r["level"] == explicit["level"]),
                           key=lambda r: r["time_error"])
            errors = np.log([r["time_error"] for r in sweep])
            walls = np.log([r["wall"] for r in sweep])
            e = explicit["time_error"]
            label = f"  level {explicit['level']}, {explicit['integrator']} {explicit['wall']:.2f} s at {e:.2e}: {integrator}"
            if not errors[0] <= np.log(e) <= errors[-1]:
                print(f"{label} outside its sweep ({sweep[0]['time_error']:.2e} .. {sweep[-1]['time_error']:.2e})")
                continue
            wall = np.exp(np.interp(np.log(e), errors, walls))
            f.write(f"{explicit['level']},{explicit['integrator']},{explicit['tolerance']},{e},{explicit['wall']},{integrator},{wall},"
                    f"{explicit['wall'] / wall}\n")
            print(f"{label} {wall:.2f} s, speed-up {explicit['wall'] / wall:.2f}x")
