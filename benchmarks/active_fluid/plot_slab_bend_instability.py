#!/usr/bin/env python3
"""Figure of doc/slab_bend_instability_3d.md from actual runs.

  plot_slab_bend_instability.py OUT.png GROWTH_RUN IN_PLANE_RUN BELOW_RUN ABOVE_RUN SCENE_RUN

Left: the Fourier amplitude of p_z (p_y for the in-plane run) at k = (2 pi, 0, 0) against
time, each next to its linear theory exp(sigma t) (slab_linear_modes.py, started at the measured
amplitude at t = 0.3 where the faster modes have decayed). Right: p_z on the plane y = 0 of the
scene's last frame, and the mode amplitude of the scene against its linear rate.
"""
import glob
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
sys.path.insert(0, os.path.join(here, "..", "..", "tests", "active_fluid"))
from topofem_statistics import read_statistics  # noqa: E402
import check_active_fluid  # noqa: E402


def amplitude_and_theory(run):
    P = check_active_fluid.parameters(run)
    s = read_statistics(os.path.join(run, "statistics"))
    t, a = s["Time"], s["Mode amplitude"]
    sigma = check_active_fluid.slab(P)[0]
    i = np.searchsorted(t, 0.3)
    return P, t, a, a[i] * np.exp(sigma * (t - t[i])), sigma


def main():
    out, growth, in_plane, below, above, scene = sys.argv[1:7]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    ax = axes[0]
    for run, label in ((growth, "delta p_z, 1.5 x threshold"), (above, "delta p_z, 1.01 x"),
                       (below, "delta p_z, 0.99 x"), (in_plane, "delta p_y (in-plane), 1.5 x")):
        P, t, a, theory, sigma = amplitude_and_theory(run)
        line, = ax.semilogy(t, a, lw=2, label=f"{label}: theory sigma = {sigma:.4g}")
        ax.semilogy(t, theory, "k--", lw=1)
    ax.set_xlabel("t")
    ax.set_ylabel("|Fourier amplitude at k = (2 pi, 0, 0)|")
    ax.set_title("8 x 1 x 8 Q2 cells (CI runs); dashed: linear theory")
    ax.legend(fontsize=8)

    P, t, a, theory, sigma = amplitude_and_theory(scene)
    ax = axes[1]
    ax.semilogy(t, a, lw=2, label="scene: amplitude of p_z")
    ax.semilogy(t, theory, "k--", lw=1, label=f"linear theory sigma = {sigma:.4g}")
    ax.set_xlabel("t")
    ax.set_title("prm/slab_bend_instability_3d.prm (1.5 x threshold)")
    ax.legend(fontsize=8)

    frames = sorted(glob.glob(os.path.join(scene, "*.vtu")) + glob.glob(os.path.join(scene, "*", "*.vtu")))
    mesh = meshio.read(frames[-1])
    x = mesh.points
    p = mesh.point_data["polarity"]
    on_plane = np.abs(x[:, 1]) < 1e-9
    ax = axes[2]
    c = ax.tricontourf(x[on_plane, 0], x[on_plane, 2], p[on_plane, 2], 21, cmap="RdBu_r")
    fig.colorbar(c, ax=ax, label="p_z")
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("z (plates at 0 and 1)")
    ax.set_title("scene: p_z on the plane y = 0, final state")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
