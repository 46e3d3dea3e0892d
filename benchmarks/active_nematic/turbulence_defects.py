#!/usr/bin/python3
"""Defect density of active nematic turbulence against the activity (not in CI: about 15-25
minutes per run on one core).

  turbulence_defects.py TOPOFEM OUTDIR [--zeta 1 2] [--seeds 1] [--gamma 0.1] [--from 40] [--to 60]

Runs prm/nematic_turbulence.prm (extensile, flow tumbling xi = 0, periodic box 32 x 32, h = 0.5)
with Gamma, zeta and the perturbation's seed overridden and the adaptive step (Tolerance 1e-3;
the fixed step of the scene runs away at Gamma = 0.1), into OUTDIR/zeta_Z_seed_S (a run whose
statistics.csv exists is not repeated). Times are compared in units of the active time eta/zeta
(eta = 1): each run ends at t = TO/zeta. For each run: the number of +-1/2 defects over time and
its time mean over t zeta in [FROM, TO], as a density n per unit area, and n l_a^2 with the
active length l_a = sqrt(L1/zeta) (L1 = 1): in developed active turbulence the defect spacing
follows l_a, so n l_a^2 is the same at every activity (n proportional to zeta/L1). Writes OUTDIR/turbulence_defects.csv
and turbulence_defects.png (defects over time per run).
"""
import argparse
import csv
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("topofem")
p.add_argument("outdir")
p.add_argument("--zeta", type=float, nargs="+", default=[1.0, 2.0])
p.add_argument("--seeds", type=int, nargs="+", default=[1])
p.add_argument("--gamma", type=float, default=0.1)
p.add_argument("--from", dest="start", type=float, default=40.0)
p.add_argument("--to", dest="stop", type=float, default=60.0)
a = p.parse_args()
scene = os.path.join(here, "..", "..", "prm", "nematic_turbulence.prm")
os.makedirs(a.outdir, exist_ok=True)
rows = []
for zeta in a.zeta:
    for seed in a.seeds:
        run = os.path.abspath(os.path.join(a.outdir, f"zeta_{zeta:g}_seed_{seed}"))
        if not os.path.exists(os.path.join(run, "statistics.csv")):
            prm = run + ".prm"
            with open(prm, "w") as f:
                f.write(f"include {os.path.abspath(scene)}\nset Output directory = {run}\n"
                        "subsection Active nematic\n  subsection Physics\n"
                        f"    set Gamma = {a.gamma:g}\n    set zeta = {zeta:g}\n  end\n"
                        f"  subsection Initial order\n    set Seed = {seed}\n  end\n"
                        f"  subsection Time stepping\n    set End time = {a.stop / zeta:g}\n"
                        "    set Fixed time step = false\n    set Tolerance = 1e-3\n  end\n"
                        "  subsection Output\n    set Format = none\n  end\nend\n")
            subprocess.run([a.topofem, prm], check=True, stdout=subprocess.DEVNULL)
        s = read_statistics(os.path.join(run, "statistics"))
        t, n = s["Time"], s["Defects"]
        keep = (t * zeta >= a.start) & (t * zeta <= a.stop * (1 + 1e-12))
        # time average (the adaptive steps are uneven): trapezoidal over t >= start
        tk, nk = t[keep], n[keep]
        mean = float(((nk[1:] + nk[:-1]) * (tk[1:] - tk[:-1])).sum() / (2 * (tk[-1] - tk[0])))
        area = 32.0 * 32.0
        density = mean / area
        rows.append(dict(zeta=zeta, seed=seed, steps=len(t) - 1, mean_defects=mean, max_defects=int(n.max()),
                         first_defect_time=float(t[n > 0][0]) if (n > 0).any() else float("nan"),
                         density=density, density_la2=density / zeta, t=t, n=n))
        print(f"zeta {zeta:g} seed {seed}: {len(t) - 1} steps, defects first at t = {rows[-1]['first_defect_time']:.4g}, "
              f"max {rows[-1]['max_defects']}, mean over t zeta in [{a.start:g}, {a.stop:g}]: {mean:.3f} -> n = {density:.4g}, "
              f"n l_a^2 = {density / zeta:.4g}")
with open(os.path.join(a.outdir, "turbulence_defects.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["zeta", "seed", "steps", "first_defect_time", "max_defects", "mean_defects", "density", "density_la2"])
    for r in rows:
        w.writerow([r["zeta"], r["seed"], r["steps"], r["first_defect_time"], r["max_defects"], r["mean_defects"],
                    r["density"], r["density_la2"]])
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for r in rows:
        ax.plot(r["t"] * r["zeta"], r["n"], label=f"zeta {r['zeta']:g}, seed {r['seed']}")
    ax.axvline(a.start, color="gray", lw=0.8)
    ax.set_xlabel("t zeta / eta")
    ax.set_ylabel("+-1/2 defects")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.outdir, "turbulence_defects.png"), dpi=120)
except ImportError:
    pass
