#!/usr/bin/env python3
"""Summary of stiff_e2.sh: per run the time error of the final mode amplitude
(against the reference run), wall time, steps and rejected steps; for each
explicit run the IMEX wall time at the same error (log-log interpolation
between the IMEX runs) and the speed-up. Writes summary.csv beside the runs."""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

out = sys.argv[1]
reference = read_statistics(os.path.join(out, "reference", "statistics"))["Mode amplitude"][-1]
rows = []
for run in sorted(glob.glob(os.path.join(out, "*_*"))):
    if not os.path.isdir(run):
        continue
    s = read_statistics(os.path.join(run, "statistics"))
    name = os.path.basename(run)
    rows.append((name.split("_")[0], float(name.split("_")[1]), abs(s["Mode amplitude"][-1] / reference - 1),
                 s["Wall time"][-1], len(s["Time"]) - 1, int(s["Rejected steps"][-1])))
with open(os.path.join(out, "summary.csv"), "w") as f:
    f.write("integrator,tolerance,error,wall,steps,rejected\n")
    for r in rows:
        f.write(",".join(str(v) for v in r) + "\n")
        print(f"{r[0]:9s} tol {r[1]:.0e}: error {r[2]:.3e}, wall {r[3]:.3f} s, {r[4]} steps ({r[5]} rejected)")
imex = sorted((r for r in rows if r[0] == "imex"), key=lambda r: r[2])
errors = np.log([r[2] for r in imex])
walls = np.log([r[3] for r in imex])
for r in (r for r in rows if r[0] == "explicit"):
    if not errors[0] <= np.log(r[2]) <= errors[-1]:
        print(f"explicit tol {r[1]:.0e}: error {r[2]:.3e} outside the IMEX sweep")
        continue
    wall = np.exp(np.interp(np.log(r[2]), errors, walls))
    print(f"explicit tol {r[1]:.0e}: error {r[2]:.3e} in {r[3]:.3f} s; IMEX at that error {wall:.3f} s: "
          f"speed-up {r[3] / wall:.2f}x")
