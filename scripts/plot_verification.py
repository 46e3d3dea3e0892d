#!/usr/bin/env python3
"""Convergence plots of doc/verification.md, drawn from the outputs of the test suite.

  plot_verification.py BUILD_DIR OUT.png      (after `ctest` in BUILD_DIR)

Panels: (1) Stokes, the manufactured solution of deal.II's step-56 in 2D and 3D (errors against
DoFs, Q2/Q1); (2) the active fluid's manufactured solution of the full coupled system (A10,
levels 3-5); (3) the ALE expanding annulus (prescribed wall motion, exact solution, levels 2-4);
(4) mode-2 and mode-3 relaxation of a viscous drop against the small-amplitude Stokes theory
lambda_n = n sigma / (2 eta R). Reference slopes are dashed. A missing test output is skipped
with a note on the panel.
"""
import csv
import json
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def table(path):
    if not os.path.exists(path):
        return None
    rows = list(csv.DictReader(open(path)))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def value(run, *path):
    p = json.load(open(os.path.join(run, "parameters.json")))
    for k in path:
        p = p[k]
    return float(p["value"])


def slope(ax, x, y, order, label):
    """A dashed reference line of the given order, a factor 2 below the finest point."""
    x = np.asarray(x, dtype=float)
    i = np.argmin(x)
    ax.loglog(x, 0.5 * y[i] * (x / x[i]) ** order, "k--", linewidth=0.8)
    j = np.argmax(x)
    ax.annotate(label, (x[j], 0.5 * y[i] * (x[j] / x[i]) ** order), fontsize=7)


def missing(ax, what):
    ax.text(0.5, 0.5, f"no output of\n{what}\n(run ctest first)", ha="center", va="center",
            transform=ax.transAxes)


def finish(ax, drawn, tests, x_label, y_label, title):
    if not drawn:
        missing(ax, tests)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=6)


def stokes_panel(ax, tests):
    drawn = False
    for name, marker in (("stokes_step56_2d", "o"), ("stokes_step56_3d", "s")):
        t = table(os.path.join(tests, "stokes", name, "convergence.csv"))
        if t is None:
            continue
        dim = 3 if "3d" in name else 2
        h = t["Cells"] ** (-1.0 / dim)
        for key, colour in (("u L2 error", "C0"), ("u H1 error", "C1"), ("p L2 error", "C2")):
            ax.loglog(h, t[key], marker + "-", color=colour, label=f"{dim}D {key}")
        if dim == 2:
            slope(ax, h, t["u L2 error"], 3, "h^3")
            slope(ax, h, t["u H1 error"], 2, "h^2")
        drawn = True
    finish(ax, drawn, "stokes_step56_2d/3d", "h (cells^(-1/dim))", "error",
           "Stokes, step-56 manufactured solution (Q2/Q1)")


def levels_panel(ax, runs, keys, title, dim, orders):
    rows = []
    for run in runs:
        t = table(os.path.join(run, "statistics.csv"))
        if t is not None:
            cells = t["Cells"][-1] if "Cells" in t else None
            rows.append((run, t, cells))
    if len(rows) < 2:
        missing(ax, os.path.basename(runs[0]))
        ax.set_title(title, fontsize=9)
        return
    if rows[0][2] is not None:
        h = np.array([r[2] ** (-1.0 / dim) for r in rows])
    else:  # levels of a uniformly refined mesh: h halves per level
        h = 0.5 ** np.arange(len(rows))
    for (key, label), colour, order in zip(keys, ("C0", "C1", "C2", "C3"), orders):
        e = np.array([r[1][key][-1] for r in rows])
        ax.loglog(h, e, "o-", color=colour, label=label)
        if order:
            slope(ax, h, e, order, f"h^{order}")
    ax.set_xlabel("h" if rows[0][2] is not None else "h (relative to the coarsest level)")
    ax.set_ylabel("error at the final time")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=6)


def drop_panel(ax, tests):
    drawn = False
    for name, n, colour in (("stokes_ale_drop_mode2", 2, "C0"), ("stokes_ale_drop_mode3", 3, "C1")):
        run = os.path.join(tests, "stokes", name)
        t = table(os.path.join(run, "statistics.csv"))
        if t is None:
            continue
        eta = value(run, "Stokes", "Viscosity")
        sigma = value(run, "Stokes", "Moving mesh", "Surface tension")
        radius = math.sqrt(t["Volume"][0] / math.pi)
        rate = n * sigma / (2 * eta * radius)
        a = abs(t["Surface mode cos"])
        ax.semilogy(t["Time"], a, "o", color=colour, markersize=3, label=f"n = {n}, TopoFEM")
        ax.semilogy(t["Time"], a[0] * np.exp(-rate * t["Time"]), "-", color=colour,
                    label=f"n = {n}, theory exp(-{rate:.4g} t)")
        drawn = True
    finish(ax, drawn, "stokes_ale_drop_mode2/3", "t", "|a_n|", "viscous drop under surface tension (ALE free surface)")


def main():
    build, out = sys.argv[1:3]
    tests = os.path.join(build, "tests")
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    stokes_panel(axes[0][0], tests)
    af = os.path.join(tests, "active_fluid")
    levels_panel(axes[0][1], [os.path.join(af, f"active_fluid_a10_space_level{L}") for L in (3, 4, 5)],
                 [("Velocity error", "v L2"), ("Velocity H1 error", "v H1"), ("Polarity error", "p L2"),
                  ("Polarity H1 error", "p H1")],
                 "active fluid, manufactured solution of the coupled system (A10)", 2, (None, 2, 3, 2))
    st = os.path.join(tests, "stokes")
    levels_panel(axes[1][0], [os.path.join(st, n) for n in ("stokes_ale_expanding_annulus",
                                                              "stokes_ale_expanding_annulus_level3",
                                                              "stokes_ale_expanding_annulus_level4")],
                 [("u L2 error", "u L2"), ("u H1 error", "u H1"), ("p L2 error", "p L2")],
                 "ALE expanding annulus at t = 0.5 (moving walls, exact solution)", 2, (3, 2, None))
    drop_panel(axes[1][1], tests)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print("wrote", out)


if __name__ == "__main__":
    main()
