#!/usr/bin/env python3
"""Errors of the M1/M2 runs against their reference at the nodes of each run's
mesh (nested uniform meshes: every node of a coarse run is a node of the
reference), with wall time and steps; writes results/summary.csv and
doc/images/active_fluid_error_vs_time.png.

  summarize.py RESULTS              (from the runs of run.sh)
  summarize.py RESULTS --plot-only  (only the picture, from the committed RESULTS/summary.csv)"""
import csv
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import meshio
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

out = sys.argv[1]
plot_only = sys.argv[2:] == ["--plot-only"]


def last_frame(run):
    files = sorted(glob.glob(os.path.join(run, "solution", "*.vtu")))
    m = meshio.read(files[-1])
    keys = np.round(m.points[:, :2] * 1e6).astype(np.int64)
    return {tuple(k): i for i, k in enumerate(keys)}, m.point_data


rows = []
for case in ("M1", "M2") if not plot_only else ():
    ref_index, ref = last_frame(os.path.join(out, f"{case}_L6_IMEX_BDF2_1e-8"))
    for run in sorted(glob.glob(os.path.join(out, f"{case}_L[2-5]_*"))):
        index, data = last_frame(run)
        common = [k for k in index if k in ref_index]
        a = np.array([index[k] for k in common])
        b = np.array([ref_index[k] for k in common])
        errors = {}
        for field in ("polarity", "velocity"):
            d = data[field][a] - ref[field][b]
            errors[field] = np.sqrt(np.mean(np.sum(d * d, axis=1)) / np.mean(np.sum(ref[field][b] ** 2, axis=1)))
        s = read_statistics(os.path.join(run, "statistics"))
        name = os.path.basename(run)
        level, integrator = name.split("_")[1][1:], "IMEX BDF2" if "IMEX" in name else "explicit ABM2"
        rows.append((case, int(level), integrator, errors["polarity"], errors["velocity"], s["Wall time"][-1],
                     int(s["Step"][-1]), int(s["Rejected steps"][-1]), s["Max velocity"][-1]))

if plot_only:
    with open(os.path.join(out, "summary.csv")) as f:
        for r in list(csv.reader(f))[1:]:
            rows.append((r[0], int(r[1]), r[2], *(float(x) for x in r[3:6]), int(r[6]), int(r[7]), float(r[8])))
else:
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write("case,level,integrator,p relative L2 error,v relative L2 error,wall time (s),steps,rejected,"
                "max |v|\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")
for r in rows:
    print("%s L%d %-14s  p %.2e  v %.2e  %7.2f s  %5d steps (%d rejected)  max|v| %.4f" % r)

fig, axes = plt.subplots(1, 2, figsize=(10, 4))
# TopoSPAM (reference README): Gd = 54 wall time on one core, and its own resolution
# error, the Gd 36-54 difference of v (an optimistic estimate of its error).
for ax, case, topospam, topospam_error in zip(axes, ("M1", "M2"), (60.0, 86.0), (0.033, 0.042)):
    for integrator, marker in (("IMEX BDF2", "o-"), ("explicit ABM2", "s--")):
        sel = [r for r in rows if r[0] == case and r[2] == integrator]
        ax.loglog([r[5] for r in sel], [r[4] for r in sel], marker, label=f"TopoFEM Q2, {integrator}")
    ax.loglog([topospam], [topospam_error], "k*", markersize=12, label="TopoSPAM Gd=54 (Gd 36-54 difference)")
    ax.set_title(f"{case}: velocity error at t = 0.5")
    ax.set_xlabel("wall time (s, 1 core)")
    ax.set_ylabel("relative L2 error of v")
    ax.legend(fontsize=8)
fig.tight_layout()
image = os.path.join(os.path.dirname(__file__), "..", "..", "doc", "images", "active_fluid_error_vs_time.png")
fig.savefig(image, dpi=120)
print("wrote", image)
