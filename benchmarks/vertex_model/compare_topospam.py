#!/usr/bin/python3
"""Compares a TopoFEM organoid run (prm/organoid_rotation.prm) with TopoSPAM's
frames of the same case (../shared/reference/topospam/vertex_model/organoid_run).

For every TopoSPAM frame k (time t = 2k) it evaluates, from the frame alone:
  Omega   least-squares rigid rotation of the junction velocities
          v = (vertex_pos_a - vertex_prev_pos_a) / dt (dt = 0.2, one step),
  W       TopoFEM's work function (fan areas about the junction mean, K = A0 = 1,
          Lambda = 0.2 = 2 x bond_Tension, which is what TopoSPAM's forces use),
  Phi     rotational order |sum n_a x p_a| / Nc (p normalised: TopoSPAM's |p| is soft),
  q       mean shape index P / sqrt(A),
and prints them next to TopoFEM's statistics at the same times; writes
compare_topospam.csv and compare_topospam.png into TopoFEM's output directory.

usage: compare_topospam.py TOPOFEM_OUTPUT_DIRECTORY [TOPOSPAM_RUN_DIRECTORY]
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
default_ref = os.path.normpath(os.path.join(here, "../../../shared/reference/topospam/vertex_model/organoid_run"))




def rigid_rotation(x, v):
    r2 = np.einsum("ij,ij->i", x, x)
    M = np.eye(3) * r2.sum() - x.T @ x
    return np.linalg.solve(M, np.cross(x, v).sum(axis=0))


def frame_quantities(frame, dt=0.2, K=1.0, A0=1.0, Lam=0.2):
    x = np.array(frame["vertex_pos_a"])
    xp = np.array(frame["vertex_prev_pos_a"])
    omega = rigid_rotation(x, (x - xp) / dt)
    W, rot, q = 0.0, np.zeros(3), []
    bonds = set()
    for cell, p in zip(frame["cell_vertex_ids"], frame["cells_polarity"]):
        X = x[cell]
        c = X.mean(axis=0)
        Y = np.roll(X, -1, axis=0)
        n = np.cross(X - c, Y - c)
        A = 0.5 * np.linalg.norm(n, axis=1).sum()
        L = np.linalg.norm(Y - X, axis=1).sum()
        W += 0.5 * K * (A - A0) ** 2
        for i, j in zip(cell, np.roll(cell, -1)):
            bonds.add((min(i, j), max(i, j)))
        normal = c / np.linalg.norm(c)
        p = np.array(p)
        p = p - p.dot(normal) * normal
        rot += np.cross(normal, p / np.linalg.norm(p))
        q.append(L / np.sqrt(A))
    W += Lam * sum(np.linalg.norm(x[i] - x[j]) for i, j in bonds)
    return omega, W, np.linalg.norm(rot) / len(frame["cell_vertex_ids"]), float(np.mean(q))


def main(out, ref):
    ours = read_statistics(os.path.join(out, "statistics"))
    ks = sorted(int(f[6:-5]) for f in os.listdir(ref) if f.startswith("frame_") and f.endswith(".json"))
    rows = []
    for k in ks:
        t = 2.0 * k
        omega, W, phi, q = frame_quantities(json.load(open(os.path.join(ref, f"frame_{k}.json"))))
        i = int(np.argmin(np.abs(ours["time"] - t)))
        rows.append((t, omega[2], ours["Omega_z"][i], W, ours["energy"][i], phi, ours["rotational order"][i],
                     q, ours["mean shape index"][i]))
    print("| t | Omega_z TopoSPAM | Omega_z TopoFEM | W TopoSPAM | W TopoFEM | Phi TopoSPAM | Phi TopoFEM |"
          " q TopoSPAM | q TopoFEM |\n|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| {:.0f} | {:.5f} | {:.5f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.4f} | {:.4f} |".format(*r))
    r = np.array(rows)
    late = r[:, 0] >= 20
    print(f"\nmean Omega_z for t >= 20: TopoSPAM {r[late, 1].mean():.5f}, TopoFEM {r[late, 2].mean():.5f} "
          f"(ratio {r[late, 2].mean() / r[late, 1].mean():.3f})")
    with open(os.path.join(out, "compare_topospam.csv"), "w") as f:
        f.write("time,Omega_z_topospam,Omega_z_topofem,W_topospam,W_topofem,Phi_topospam,Phi_topofem,"
                "q_topospam,q_topofem\n")
        for row in rows:
            f.write(",".join(f"{v:.8g}" for v in row) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.5))
    ax[0].plot(ours["time"], ours["Omega_z"], label="TopoFEM")
    ax[0].plot(r[:, 0], r[:, 1], "o", label="TopoSPAM")
    ax[0].set_ylabel("Omega_z")
    ax[1].plot(ours["time"], ours["energy"], label="TopoFEM")
    ax[1].plot(r[:, 0], r[:, 3], "o", label="TopoSPAM (W of its frames)")
    ax[1].set_ylabel("W")
    ax[2].plot(ours["time"], ours["rotational order"], label="TopoFEM")
    ax[2].plot(r[:, 0], r[:, 5], "o", label="TopoSPAM")
    ax[2].set_ylabel("rotational order")
    for a in ax:
        a.set_xlabel("t")
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "compare_topospam.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else default_ref)
