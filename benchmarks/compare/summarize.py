#!/usr/bin/python3
"""Collects benchmarks/compare/results/*/statistics.csv (written by run.sh) with
the run times (TopoFEM: its statistics' wall time; TopoSPAM: the wall time in its
stdout.txt) into results/summary.csv and draws
doc/images/meshfree_comparison_error_vs_time.png.
Usage: summarize.py RESULTS ACTIVE_FLUID_RUNS TOPOSPAM_REFERENCE, or summarize.py RESULTS --plot-only
(only the picture, from the committed RESULTS/summary.csv)."""
import csv
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

if sys.argv[2:] == ["--plot-only"]:
    results, runs, reference = sys.argv[1], None, None
else:
    results, runs, reference = sys.argv[1:4]


def topospam_wall_time(case):
    with open(os.path.join(reference, case, "stdout.txt")) as f:
        m = re.search(r"------\s*([0-9.]+)\(Wall\)", f.read())
    return float(m.group(1))


rows = []
for directory in sorted(glob.glob(os.path.join(results, "M[12]_*"))) if runs else ():
    name = os.path.basename(directory)
    with open(os.path.join(directory, "statistics.csv")) as f:
        errors = {r["Field"]: r for r in csv.DictReader(f)}
    case, code, run = name.split("_", 2)
    if code == "TopoSPAM":
        wall, label, level, integrator = topospam_wall_time(f"{case}_{run}"), run, "", ""
    else:
        s = read_statistics(os.path.join(runs, f"{case}_{run}", "statistics"))
        wall = s["Wall time"][-1]
        level, integrator = run.split("_")[0][1:], "IMEX BDF2" if "IMEX" in run else "explicit ABM2"
        label = f"level {level}"
    rows.append(dict(case=case, code=code, run=label, level=level, integrator=integrator, wall=wall,
                     particles=int(float(errors["polarity"]["Particles"])),
                     p=float(errors["polarity"]["Relative L2 difference"]),
                     v=float(errors["velocity"]["Relative L2 difference"])))

if runs is None:
    with open(os.path.join(results, "summary.csv")) as f:
        for r in csv.DictReader(f):
            rows.append(dict(case=r["case"], code=r["code"], run=r["run"], integrator=r["integrator"],
                             level=r["run"].split()[-1] if r["code"] != "TopoSPAM" else "",
                             particles=int(r["points compared"]), p=float(r["p relative L2 error"]),
                             v=float(r["v relative L2 error"]), wall=float(r["wall time (s)"])))
else:
    with open(os.path.join(results, "summary.csv"), "w") as f:
        f.write("case,code,run,integrator,points compared,p relative L2 error,v relative L2 error,wall time (s)\n")
        for r in rows:
            f.write(f"{r['case']},{r['code']},{r['run']},{r['integrator']},{r['particles']},{r['p']:.4g},"
                    f"{r['v']:.4g},{r['wall']:.3g}\n")
for r in rows:
    print("%(case)s %(code)-8s %(run)-8s %(integrator)-14s %(particles)6d points  p %(p).3e  v %(v).3e  %(wall)7.2f s"
          % r)

fig, axes = plt.subplots(2, 2, figsize=(11, 8))
for column, case in enumerate(("M1", "M2")):
    for row, (key, field) in enumerate((("v", "velocity"), ("p", "polarity"))):
        ax = axes[row][column]
        for integrator, marker in (("IMEX BDF2", "o-"), ("explicit ABM2", "s--")):
            sel = sorted([r for r in rows if r["case"] == case and r["integrator"] == integrator],
                         key=lambda r: int(r["level"]))
            ax.loglog([r["wall"] for r in sel], [r[key] for r in sel], marker, label=f"TopoFEM Q2, {integrator}")
            if integrator == "IMEX BDF2":
                for r in sel:
                    ax.annotate(f"L{r['level']}", (r["wall"], r[key]), textcoords="offset points", xytext=(4, 4),
                                fontsize=7)
        sel = [r for r in rows if r["case"] == case and r["code"] == "TopoSPAM"]
        ax.loglog([r["wall"] for r in sel], [r[key] for r in sel], "k*-", markersize=11, label="TopoSPAM DC-PSE")
        for r in sel:
            ax.annotate(r["run"], (r["wall"], r[key]), textcoords="offset points", xytext=(4, -10), fontsize=8)
        ax.set_title(f"{case}: {field} at t = 0.5 against TopoFEM level 6", fontsize=10)
        ax.set_xlabel("wall time (s, 1 core)")
        ax.set_ylabel(f"relative L2 error of {key}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
fig.tight_layout()
image = os.path.join(os.path.dirname(__file__), "..", "..", "doc", "images", "meshfree_comparison_error_vs_time.png")
fig.savefig(image, dpi=110)
print("wrote", image)
