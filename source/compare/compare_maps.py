#!/usr/bin/python3
"""Maps of a TopoFEM comparison run (set Model = compare): for every compared
field, meshfree | FEM | difference side by side at the particles, written to
<run>/maps/<field>.png. Usage: /usr/bin/python3 compare_maps.py <run directory>"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

run = sys.argv[1] if len(sys.argv) > 1 else "."
with open(os.path.join(run, "particles.csv")) as f:
    header = next(csv.reader(f))
data = np.loadtxt(os.path.join(run, "particles.csv"), delimiter=",", skiprows=1, ndmin=2)
column = {name: i for i, name in enumerate(header)}
x, y = data[:, column["x"]], data[:, column["y"]]

numbers = {}
statistics = os.path.join(run, "statistics.csv")
if os.path.exists(statistics):
    with open(statistics) as f:
        for row in csv.DictReader(f):
            numbers[row["Field"]] = row

fields = []
for name in header[3:]:
    kind, field, _ = name.split(":")
    if field not in fields:
        fields.append(field)

os.makedirs(os.path.join(run, "maps"), exist_ok=True)
triangulation = mtri.Triangulation(x, y)
for field in fields:
    panels = []
    for kind in ("meshfree", "fem", "difference"):
        cols = [column[n] for n in header if n.startswith(f"{kind}:{field}:")]
        panels.append(data[:, cols])
    vector = panels[0].shape[1] > 1
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.3))
    scale = np.linalg.norm(panels[1], axis=1).max() if vector else None
    for ax, values, title in zip(axes, panels, ("meshfree", "FEM at the particles", "meshfree - FEM")):
        shown = np.linalg.norm(values, axis=1) if vector else values[:, 0]
        if title != "meshfree - FEM":
            lo, hi = (0, scale) if vector else (min(panels[0].min(), panels[1].min()),
                                                max(panels[0].max(), panels[1].max()))
        else:
            lo, hi = (0, shown.max()) if vector else (-np.abs(shown).max(), np.abs(shown).max())
        if hi <= lo:
            hi = lo + 1e-30
        image = ax.tripcolor(triangulation, shown, shading="gouraud", vmin=lo, vmax=hi,
                             cmap="viridis" if title != "meshfree - FEM" or vector else "RdBu_r")
        fig.colorbar(image, ax=ax, shrink=0.85)
        if vector:
            step = max(1, int(np.sqrt(len(x) / 400)))
            ax.quiver(x[::step], y[::step], values[::step, 0], values[::step, 1], color="w", width=0.003)
        ax.set_aspect("equal")
        ax.set_title(f"{field}: {title}" + (" (|.|)" if vector else ""), fontsize=10)
    if field in numbers:
        r = numbers[field]
        fig.suptitle("%s (meshfree '%s'): relative L2 difference %.3g, max %.3g (%d particles, t = %s)"
                     % (field, r["Meshfree field"], float(r["Relative L2 difference"]),
                        float(r["Max difference"]), int(float(r["Particles"])), r["Time"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "maps", field.replace(" ", "_") + ".png"), dpi=90)
    plt.close(fig)
    print("wrote", os.path.join(run, "maps", field.replace(" ", "_") + ".png"))
