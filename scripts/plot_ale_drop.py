#!/usr/bin/python3
"""Figure of a drop-relaxation run (prm/ale_drop_relaxation.prm): the moving mesh at
the first and the last frame, and the decay of the free surface's mode against
the small-amplitude theory n sigma / (2 eta R).

Usage: scripts/plot_ale_drop.py RUN_DIRECTORY OUT.png [--mode 3]"""
import argparse
import csv
import os
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import meshio
import numpy as np

p = argparse.ArgumentParser()
p.add_argument("run")
p.add_argument("out")
p.add_argument("--mode", type=int, default=3)
a = p.parse_args()

rows = list(csv.DictReader(open(os.path.join(a.run, "statistics.csv"))))
t = np.array([float(r["Time"]) for r in rows])
amplitude = np.abs([float(r["Surface mode cos"]) for r in rows])
volume = np.array([float(r["Relative volume change"]) for r in rows])

frames = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(os.path.join(a.run, "solution.pvd")).iter("DataSet")]
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5))
from matplotlib.collections import PolyCollection

for k, colour in ((0, "tab:blue"), (len(frames) - 1, "tab:orange")):
    time, name = frames[k]
    polygons = []
    for piece in ET.parse(os.path.join(a.run, name)).getroot().iter("Piece"):
        mesh = meshio.read(os.path.join(a.run, os.path.dirname(name), piece.get("Source")))
        for block in mesh.cells:
            if block.type == "quad":
                polygons += [mesh.points[c][:, :2] for c in block.data]
    left.add_collection(PolyCollection(polygons, facecolors="none", edgecolors=colour, linewidths=0.3))
    left.plot([], [], color=colour, label=f"mesh at t = {time:g}")
left.autoscale()
left.set_aspect("equal")
left.set_title("the moving mesh")
left.legend(loc="upper right", fontsize=8)
rate = a.mode / 2.0
right.semilogy(t, amplitude, label=f"TopoFEM |a_{a.mode}|")
right.semilogy(t, amplitude[0] * np.exp(-rate * t), "--", label=f"theory exp(-{rate:g} t)")
right.set_xlabel("t")
right.set_title(f"mode {a.mode}; largest area change {np.abs(volume).max():.1e}")
right.legend()
fig.tight_layout()
fig.savefig(a.out, dpi=120)
print("wrote", a.out)
