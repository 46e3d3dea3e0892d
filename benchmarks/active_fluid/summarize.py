#!/usr/bin/env python3
"""Errors of the runs of run.sh against their case's reference (level 6, Q3,
IMEX BDF3, the tightest tolerance run.sh gives it) at the mesh vertices they share (nested uniform
meshes: every vertex of a coarse run is a node of the reference output), with
wall time, steps and DoFs; writes results/summary.csv, the Pareto fronts
(least wall time reaching an error) in results/pareto.csv, and
doc/images/active_fluid_error_vs_time.png (v error against wall time: per case
one curve per integrator and element degree, its Pareto front over level and
tolerance).

  summarize.py RESULTS              (from the runs of run.sh)
  summarize.py RESULTS --plot-only  (only the picture, from the committed RESULTS/summary.csv)"""
import csv
import glob
import os
import re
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
CASES = ("M1", "M2", "dish")
# Velocity errors of the Pareto table: the dish's anchored walls keep its errors above 1e-3.
TARGETS = {"M1": (1e-2, 1e-3, 1e-4), "M2": (1e-2, 1e-3, 1e-4), "dish": (1e-1, 3e-2, 1e-2)}
NAME = re.compile(r"^(M1|M2|dish)_L(\d)_Q(\d)_(IMEXBDF2|IMEXBDF3|explicitABM2)_([0-9e.-]+)$")
LABEL = {"IMEXBDF2": "IMEX BDF2", "IMEXBDF3": "IMEX BDF3", "explicitABM2": "explicit ABM2"}
COLUMNS = ["case", "level", "degree", "integrator", "tolerance", "p error", "v error", "wall", "steps",
           "rejected", "dofs"]


def last_frame(run):
    files = sorted(glob.glob(os.path.join(run, "solution", "*.vtu")))
    m = meshio.read(files[-1])
    keys = np.round(m.points[:, :2] * 1e6).astype(np.int64)
    return {tuple(k): i for i, k in enumerate(keys)}, m.point_data


def dofs(run):
    """p, v and Pi DoFs from the start-up line of the run's log."""
    with open(os.path.join(run, "log.txt")) as f:
        text = f.read()
    found = re.search(r"\((\d+) DoFs\), v/Pi Q\d/Q\d \((\d+) DoFs\)", text)
    return int(found.group(1)) + int(found.group(2))


rows = []
if plot_only:
    with open(os.path.join(out, "summary.csv")) as f:
        for r in csv.DictReader(f):
            rows.append({c: (r[c] if c in ("case", "integrator") else float(r[c])) for c in COLUMNS})
else:
    for case in CASES:
        references = glob.glob(os.path.join(out, f"{case}_L6_Q3_IMEXBDF3_*"))
        if not references:
            continue
        if len(references) > 1:
            sys.exit(f"several references for {case}: {references}")
        ref_index, ref = last_frame(references[0])
        for run in sorted(glob.glob(os.path.join(out, f"{case}_L*"))):
            match = NAME.match(os.path.basename(run))
            if not match or run == references[0] or not os.path.exists(os.path.join(run, "statistics.csv")):
                continue
            index, data = last_frame(run)
            common = [k for k in index if k in ref_index]
            a = np.array([index[k] for k in common])
            b = np.array([ref_index[k] for k in common])
            errors = {}
            for field in ("polarity", "velocity"):
                d = data[field][a] - ref[field][b]
                errors[field] = np.sqrt(np.mean(np.sum(d * d, axis=1)) / np.mean(np.sum(ref[field][b] ** 2, axis=1)))
            s = read_statistics(os.path.join(run, "statistics"))
            rows.append({"case": case, "level": int(match.group(2)), "degree": int(match.group(3)),
                         "integrator": LABEL[match.group(4)], "tolerance": float(match.group(5)),
                         "p error": errors["polarity"], "v error": errors["velocity"], "wall": s["Wall time"][-1],
                         "steps": int(s["Step"][-1]), "rejected": int(s["Rejected steps"][-1]), "dofs": dofs(run)})
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join(str(r[c]) for c in COLUMNS) + "\n")
for r in rows:
    print(f"{r['case']:4s} L{int(r['level'])} Q{int(r['degree'])} {r['integrator']:13s} tol {r['tolerance']:.0e}  "
          f"p {r['p error']:.2e}  v {r['v error']:.2e}  {r['wall']:8.2f} s  {int(r['steps']):5d} steps "
          f"({int(r['rejected'])} rejected)  {int(r['dofs'])} DoFs")


def front(selection):
    """The Pareto front (wall, v error): runs no other run beats in both."""
    points = sorted((r["wall"], r["v error"]) for r in selection)
    best, kept = np.inf, []
    for wall, error in points:
        if error < best:
            kept.append((wall, error))
            best = error
    return kept


curves = [(i, q) for i in ("IMEX BDF2", "IMEX BDF3", "explicit ABM2") for q in (2, 3)]
with open(os.path.join(out, "pareto.csv"), "w") as f:
    f.write("case,integrator,degree,target v error,least wall\n")
    for case in CASES:
        for integrator, degree in curves:
            points = front([r for r in rows if r["case"] == case and r["integrator"] == integrator
                            and r["degree"] == degree])
            for target in TARGETS[case]:
                reach = [w for w, e in points if e <= target]
                f.write(f"{case},{integrator},{degree},{target},{min(reach) if reach else ''}\n")

plotted = [c for c in CASES if any(r["case"] == c for r in rows)]
fig, axes = plt.subplots(1, len(plotted), figsize=(5 * len(plotted), 4.3), squeeze=False)
axes = axes[0]
# TopoSPAM (reference README): Gd = 54 wall time on one core, and its own resolution
# error, the Gd 36-54 difference of v (an optimistic estimate of its error).
topospam = {"M1": (60.0, 0.033), "M2": (86.0, 0.042)}
styles = {"IMEX BDF2": "o-", "IMEX BDF3": "^-", "explicit ABM2": "s--"}
for ax, case in zip(axes, plotted):
    for integrator, degree in curves:
        points = front([r for r in rows if r["case"] == case and r["integrator"] == integrator and r["degree"] == degree])
        if points:
            ax.loglog(*zip(*points), styles[integrator], color="C0" if degree == 2 else "C3",
                      label=f"{integrator}, Q{degree}", alpha=0.85)
    if case in topospam:
        ax.loglog([topospam[case][0]], [topospam[case][1]], "k*", markersize=12,
                  label="TopoSPAM Gd=54 (Gd 36-54 difference)")
    ax.set_title(f"{case}: velocity error at t = 0.5")
    ax.set_xlabel("wall time (s, 1 core)")
    ax.set_ylabel("relative L2 error of v (vertices)")
    ax.legend(fontsize=7)
fig.tight_layout()
image = os.path.join(os.path.dirname(__file__), "..", "..", "doc", "images", "active_fluid_error_vs_time.png")
fig.savefig(image, dpi=120)
print("wrote", image)
