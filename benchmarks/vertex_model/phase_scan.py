#!/usr/bin/python3
"""Phase scan of the organoid (prm/organoid_phase_scan.prm) over the traction F
and the alignment rate gamma_p: each point is the base scene included with two
overrides, run by `topofem`; the second half of each run is classified as
rotating (F > 0 and rotational order Phi > 0.3: the traction torque is coherent),
fluid (T1 rate per cell > 1e-3 per unit time) or arrested. Omega/Omega_1 compares
the rotation with the rigid rotation at full order, Omega_1 = (3/2)(Nc/Nv) F/(xi R). Writes phase_scan.csv and phase_scan.png into the output directory.

usage: phase_scan.py TOPOFEM_EXECUTABLE OUTPUT_DIRECTORY
"""
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
base = os.path.normpath(os.path.join(here, "../../prm/organoid_phase_scan.prm"))
tractions = [0.0, 0.01, 0.02, 0.05, 0.1, 0.2]
alignments = [0.0, 0.005, 0.05, 0.5]


def main(exe, out):
    os.makedirs(out, exist_ok=True)
    results = []
    for F in tractions:
        for g in alignments:
            d = os.path.abspath(os.path.join(out, f"F{F}_g{g}"))
            scene = d + ".prm"
            with open(scene, "w") as f:
                f.write(f"include {base}\nset Output directory = {d}\n"
                        f"subsection Vertex model\n subsection Activity\n  set Traction = {F}\n end\n"
                        f" subsection Polarity\n  set Alignment rate = {g}\n end\nend\n")
            rc = subprocess.run([exe, scene], stdout=subprocess.DEVNULL,
                                cwd=os.path.normpath(os.path.join(here, "../.."))).returncode
            if rc != 0:
                results.append((F, g, float("nan"), float("nan"), float("nan"), float("nan"), "failed"))
                print(f"F = {F:5.3f}  gamma_p = {g:5.3f}:  run failed (exit code {rc})", flush=True)
                continue
            s = read_statistics(os.path.join(d, "statistics"))
            half = s["time"] >= 0.5 * s["time"].max()
            phi = float(np.mean(s["rotational order"][half]))
            omega = float(np.mean(np.abs(s["|Omega|"][half])))
            t = s["time"][half]
            t1_rate = float((s["T1 total"][half][-1] - s["T1 total"][half][0]) / max(t[-1] - t[0], 1e-12) / 200)
            shape = float(np.mean(s["mean shape index"][half]))
            omega1 = 1.5 * 200 / 396 * F / (1.0 * 3.9894228) if F > 0 else float("nan")
            phase = "rotating" if (F > 0 and phi > 0.3) else ("fluid" if t1_rate > 1e-3 else "arrested")
            results.append((F, g, phi, omega, t1_rate, shape, phase))
            print(f"F = {F:5.3f}  gamma_p = {g:5.3f}:  Phi = {phi:.3f}  |Omega| = {omega:.2e}  "
                  f"Omega/Omega_1 = {omega / omega1:.3f}  T1/cell/time = {t1_rate:.2e}  q = {shape:.3f}  -> {phase}",
                  flush=True)
    with open(os.path.join(out, "phase_scan.csv"), "w") as f:
        f.write("F,gamma_p,rotational_order,Omega,T1_rate_per_cell,mean_shape_index,phase\n")
        for r in results:
            f.write(",".join(str(v) for v in r) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"rotating": "tab:red", "fluid": "tab:blue", "arrested": "tab:grey", "failed": "black"}
    fig, ax = plt.subplots(figsize=(5, 4))
    for F, g, phi, omega, t1, q, phase in results:
        ax.scatter(tractions.index(F), alignments.index(g), s=80 + 400 * np.nan_to_num(phi), c=colours[phase])
    ax.set_xticks(range(len(tractions)), [str(F) for F in tractions])
    ax.set_yticks(range(len(alignments)), [str(g) for g in alignments])
    ax.set_xlabel("traction F")
    ax.set_ylabel("alignment rate gamma_p")
    ax.set_title("organoid phases (size ~ rotational order)")
    for p, c in colours.items():
        ax.scatter([], [], c=c, label=p)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "phase_scan.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
