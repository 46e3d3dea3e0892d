#!/usr/bin/python3
"""Maps of a TopoFEM comparison run (set Model = compare), written to <run>/maps/:
- for every compared field (particles.csv): meshfree | FEM | difference side by side at the
  particles, <field>.png. A 3D cloud is shown on a planar slice: the particles within half a
  slab thickness of the plane normal to NORMAL at POSITION ('mid': through the particle closest
  to the middle of the cloud; 'auto' thickness: the median distance of a particle to its nearest
  distinct neighbour, i.e. one layer of a lattice); vectors as their magnitude with the in-plane
  components as arrows. maps/slice.csv lists the particles each map shows.
- for cell statistics (cells.csv): histograms of both frames, cell_statistics.png.
Usage: /usr/bin/python3 compare_maps.py RUN_DIRECTORY [NORMAL POSITION THICKNESS]
(defaults z mid auto; the comparison passes its 'Map slice ...' parameters)."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

run = sys.argv[1] if len(sys.argv) > 1 else "."
normal_name, position_entry, thickness_entry = (sys.argv[2:5] + ["z", "mid", "auto"][len(sys.argv[2:5]):])
os.makedirs(os.path.join(run, "maps"), exist_ok=True)

numbers = {}
statistics = os.path.join(run, "statistics.csv")
if os.path.exists(statistics):
    with open(statistics) as f:
        for row in csv.DictReader(f):
            numbers[row["Field"]] = row


def nearest_distinct_spacing(points):
    """Median distance from (up to 2000 of) the points to their nearest distinct neighbour."""
    extent = max(np.ptp(points, axis=0).max(), 1e-300)
    sample = points[:: max(1, len(points) // 2000)]
    spacing = []
    for chunk in np.array_split(sample, max(1, len(sample) // 200)):
        d = np.linalg.norm(chunk[:, None, :] - points[None, :, :], axis=2)
        d[d <= 1e-9 * extent] = np.inf
        spacing.extend(d.min(axis=1))
    return float(np.median(spacing))


def field_maps():
    with open(os.path.join(run, "particles.csv")) as f:
        header = next(csv.reader(f))
    data = np.loadtxt(os.path.join(run, "particles.csv"), delimiter=",", skiprows=1, ndmin=2)
    column = {name: i for i, name in enumerate(header)}
    xyz = data[:, [column["x"], column["y"], column["z"]]]
    extent = max(np.ptp(xyz, axis=0).max(), 1e-300)
    in_plane = [0, 1]
    selected = np.ones(len(xyz), dtype=bool)
    slice_text = ""
    if np.ptp(xyz[:, 2]) > 1e-9 * extent:  # a 3D cloud: a slice
        normal = "xyz".index(normal_name)
        in_plane = [(normal + 1) % 3, (normal + 2) % 3]
        c = xyz[:, normal]
        if position_entry == "mid":
            position = c[np.argmin(np.abs(c - 0.5 * (c.min() + c.max())))]
        else:
            position = float(position_entry)
        thickness = nearest_distinct_spacing(xyz) if thickness_entry == "auto" else float(thickness_entry)
        selected = np.abs(c - position) < 0.5 * thickness
        slice_text = f"slice {normal_name} = {position:.4g} (thickness {thickness:.3g}, {selected.sum()} particles)"
        if selected.sum() < 3:
            sys.exit(f"compare_maps.py: the slice {normal_name} = {position:g}, thickness {thickness:g}, "
                     f"holds {selected.sum()} particles (the cloud spans {c.min():g} .. {c.max():g})")
    # One particle per in-plane position for the triangulation (output nodes repeat on the faces
    # of their patches; a thick slab stacks layers): the one closest to the plane.
    rows = np.flatnonzero(selected)
    if slice_text:
        rows = rows[np.argsort(np.abs(c[rows] - position), kind="stable")]
    _, first = np.unique(np.round(xyz[rows][:, in_plane] / (1e-9 * extent)), axis=0, return_index=True)
    rows = rows[np.sort(first)]
    x, y = xyz[rows, in_plane[0]], xyz[rows, in_plane[1]]
    axis_names = ["xyz"[in_plane[0]], "xyz"[in_plane[1]]]

    fields = []
    for name in header[3:]:
        kind, field, _ = name.split(":")
        if field not in fields:
            fields.append(field)
    triangulation = mtri.Triangulation(x, y)
    if slice_text:  # a slice need not be convex (a shell, a ring): no triangles across its holes
        corners = np.stack([x[triangulation.triangles], y[triangulation.triangles]], axis=2)
        edges = np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2).max(axis=1)
        triangulation.set_mask(edges > 3 * np.median(edges))
    counts = []
    for field in fields:
        panels = []
        for kind in ("meshfree", "fem", "difference"):
            cols = [column[n] for n in header if n.startswith(f"{kind}:{field}:")]
            panels.append(data[rows][:, cols])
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
                ax.quiver(x[::step], y[::step], values[::step, in_plane[0]], values[::step, in_plane[1]],
                          color="w", width=0.003)
            ax.set_aspect("equal")
            ax.set_xlabel(axis_names[0])
            ax.set_ylabel(axis_names[1])
            ax.set_title(f"{field}: {title}" + (" (|.|)" if vector else ""), fontsize=10)
        if field in numbers:
            r = numbers[field]
            fig.suptitle("%s (meshfree '%s'): relative L2 difference %.3g, max %.3g (%d particles, t = %s)%s"
                         % (field, r["Meshfree field"], float(r["Relative L2 difference"]),
                            float(r["Max difference"]), int(float(r["Particles"])), r["Time"],
                            "\n" + slice_text if slice_text else ""), fontsize=10)
        fig.tight_layout()
        name = os.path.join(run, "maps", field.replace(" ", "_") + ".png")
        fig.savefig(name, dpi=90)
        plt.close(fig)
        counts.append((field, int(selected.sum())))
        print("wrote", name)
    with open(os.path.join(run, "maps", "slice.csv"), "w") as f:
        f.write("field,particles\n" + "".join(f"{field},{n}\n" for field, n in counts))


def cell_histograms():
    with open(os.path.join(run, "cells.csv")) as f:
        rows = list(csv.DictReader(f))
    quantities = ["area", "perimeter", "shape index", "neighbours"]
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    for ax, q in zip(axes, quantities):
        samples = {side: np.array([float(r[q]) for r in rows if r["frame"] == side]) for side in ("meshfree", "fem")}
        both = np.concatenate(list(samples.values()))
        bins = (np.arange(both.min() - 0.5, both.max() + 1.5) if q == "neighbours"
                else np.linspace(both.min(), both.max(), 25))
        for side, label in (("meshfree", "meshfree"), ("fem", "TopoFEM")):
            ax.hist(samples[side], bins=bins, histtype="step", linewidth=1.5,
                    label=f"{label}: mean {samples[side].mean():.4g}")
        title = q
        if q in numbers:
            title += " (quantile difference %.3g)" % float(numbers[q]["Relative L2 difference"])
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "maps", "cell_statistics.png"), dpi=90)
    plt.close(fig)
    print("wrote", os.path.join(run, "maps", "cell_statistics.png"))


if os.path.exists(os.path.join(run, "particles.csv")):
    field_maps()
if os.path.exists(os.path.join(run, "cells.csv")):
    cell_histograms()
