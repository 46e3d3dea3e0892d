#!/usr/bin/python3
"""Error against wall time, TopoFEM and FEniCSx, from benchmarks/stokes/results/*.csv.

Usage: benchmarks/stokes/plot_comparison.py [OUTPUT.png]
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")


def read(name):
    with open(os.path.join(here, name)) as f:
        return list(csv.DictReader(f))


def column(rows, *names):
    for n in names:
        if n in rows[0]:
            return [float(r[n]) for r in rows]
    raise KeyError(f"none of {names} in {list(rows[0])}")


fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, dim in zip(axes, ["2d", "3d"]):
    t = read(f"topofem_{dim}.csv")
    topofem_time = [a + b + c for a, b, c in zip(column(t, "Setup time"), column(t, "Assembly time"), column(t, "Solve time"))]
    ax.loglog(topofem_time, column(t, "u L2 error"), "o-", label="TopoFEM (deal.II, ML)")
    f = read(f"fenicsx_{dim}.csv")
    ax.loglog(column(f, "t_total"), column(f, "u_L2"), "s--", label="FEniCSx 0.5 (hypre)")
    ax.set_xlabel("wall time per level [s]")
    ax.set_ylabel("velocity L2 error")
    ax.set_title(f"step-56 Stokes, {dim.upper()}, Q2/Q1")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "..", "doc", "images", "stokes_error_vs_time.png")
fig.savefig(out, dpi=110)
print(out)
