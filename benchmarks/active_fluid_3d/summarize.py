#!/usr/bin/env python3
"""Cost per step of the 3D active fluid runs of run.sh: DoFs (from log.txt), wall time per step
(the mean over steps 2..N of the statistics' wall-time increments; step 1 includes the first AMG
set-ups), Stokes iterations, peak memory (GNU time, if it ran); writes results/summary.csv."""
import csv
import glob
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

out = sys.argv[1]
rows = []
for run in sorted(glob.glob(os.path.join(out, "[LS]*_np*"))):
    name = os.path.basename(run)
    log = open(os.path.join(run, "log.txt")).read()
    m = re.search(r"mesh box, (\d+) cells; p Q\d \((\d+) DoFs\), v/Pi Q\d/Q\d \((\d+) DoFs\)", log)
    cells, p_dofs, flow_dofs = (int(x) for x in m.groups())
    s = read_statistics(os.path.join(run, "statistics"))
    wall = s["Wall time"]
    per_step = [wall[i] - wall[i - 1] for i in range(2, len(wall))]
    setup_and_first = wall[1]
    memory = ""
    t = os.path.join(run, "time.txt")
    if os.path.exists(t):
        mm = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(t).read())
        memory = f"{int(mm.group(1)) / 1024:.0f}" if mm else ""
    dofs = p_dofs + flow_dofs
    step = sum(per_step) / len(per_step)
    rows.append({
        "run": name, "processes": int(name.split("np")[1].split("_")[0]), "cells": cells, "p DoFs": p_dofs,
        "v/Pi DoFs": flow_dofs, "DoFs": dofs, "start and first step (s)": f"{setup_and_first:.3g}",
        "wall per step (s)": f"{step:.3g}", "DoFs per second per step": f"{dofs / step:.3g}",
        "Stokes iterations": "/".join(str(int(x)) for x in s["Stokes iterations"][1:]),
        "peak memory (MB, whole run)": memory,
    })
with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
for r in rows:
    print(r)
