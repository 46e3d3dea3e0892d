#!/usr/bin/env python3
"""Picture of a TopoFEM run from its output directory (the scene pictures of doc/scenes.md).

  plot_scene.py OUTPUT_DIR OUT.png [--field NAME] [--slice AXIS[=VALUE]] [--frame K] [--title T]

Left: the last frame (or frame K) of the run's time series (solution.pvd, tissue.pvd or
relaxation.pvd; .pvtu pieces of MPI runs are joined):
- 2D fields: a colour map of a scalar (default: |v| where a velocity is written, else the
  polarity angle; --field picks a point-data array, its magnitude for vectors, or a component
  such as polarity_z) with the
  polarity (or the velocity) as arrows;
- 3D fields: the same on a plane of mesh nodes (--slice z, z=0.5, x, ...; default the node plane
  nearest the middle along z), arrows of the in-plane components;
- surfaces (vertex model, spring lattice): the polygons in 3D, coloured by a cell or point
  array.
Right: the run's statistics over time (the model's headline quantities), so the picture shows
the numbers the run should produce. Needs Debian's /usr/bin/python3 (numpy, matplotlib, meshio).
"""
import argparse
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET
from types import SimpleNamespace

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import topofem_statistics  # noqa: E402

# Headline statistics per model, in order of preference (the first two present are drawn).
HEADLINES = {
    "active fluid": ["Surface mode cos", "Mode amplitude", "Frank energy", "Max velocity", "Velocity error"],
    "active nematic": ["Defects", "Max velocity", "Free energy"],
    "Stokes": ["Relative volume change", "Surface mode cos", "Max nodal velocity"],
    "vertex model": ["Omega_z", "rotational order", "energy", "T1 total"],
    "spring lattice": ["energy", "max force"],
}
SERIES = ["solution.pvd", "tissue.pvd", "relaxation.pvd"]


def fail(message):
    sys.exit(f"plot_scene.py: {message}")


def scene_parameters(run):
    path = os.path.join(run, "parameters.json")
    if not os.path.exists(path):
        fail(f"{path} not found: is {run} a TopoFEM output directory?")
    return json.load(open(path))


def frames(run):
    for name in SERIES:
        pvd = os.path.join(run, name)
        if os.path.exists(pvd):
            root = ET.parse(pvd).getroot()
            return [(float(d.get("timestep")), os.path.join(run, d.get("file")))
                    for d in root.iter("DataSet")]
    return []


def read_vtp(path):
    """TopoFEM's ASCII PolyData (meshio reads no .vtp): points, polygons, lines, point and cell data."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")

    def values(array):
        n = int(array.get("NumberOfComponents", "1"))
        v = np.array((array.text or "").split(), dtype=float)
        return v.reshape(-1, n) if n > 1 else v

    points = values(piece.find("Points/DataArray"))
    cells = []
    for kind, name in (("Polys", "polygon"), ("Lines", "line")):
        block = piece.find(kind)
        if block is None:
            continue
        arrays = {a.get("Name"): values(a).astype(int) for a in block.findall("DataArray")}
        if "connectivity" not in arrays or len(arrays["offsets"]) == 0:
            continue
        starts = np.concatenate([[0], arrays["offsets"][:-1]])
        cells += [(name, [arrays["connectivity"][a:b] for a, b in zip(starts, arrays["offsets"])])]
    point_data = {a.get("Name"): values(a) for a in piece.findall("PointData/DataArray")}
    cell_data = {a.get("Name"): [values(a)] for a in piece.findall("CellData/DataArray")}
    # Polygons of a tissue have different numbers of sides: plain blocks, not meshio's arrays.
    return SimpleNamespace(points=points, cells=[SimpleNamespace(type=t, data=c) for t, c in cells],
                           point_data=point_data, cell_data=cell_data)


def read_frame(path):
    """A mesh; the pieces of a .pvtu joined (duplicate nodes are harmless here)."""
    if path.endswith(".vtp"):
        return read_vtp(path)
    if not path.endswith(".pvtu"):
        return meshio.read(path)
    base = os.path.dirname(path)
    pieces = [meshio.read(os.path.join(base, p.get("Source")))
              for p in ET.parse(path).getroot().iter("Piece")]
    points, cells, data, offset = [], {}, {}, 0
    for m in pieces:
        points.append(m.points)
        for block in m.cells:
            cells.setdefault(block.type, []).append(block.data + offset)
        for k, v in m.point_data.items():
            data.setdefault(k, []).append(v)
        offset += len(m.points)
    return meshio.Mesh(np.vstack(points), [(t, np.vstack(c)) for t, c in cells.items()],
                       point_data={k: np.concatenate(v) for k, v in data.items()})


def magnitude(values):
    return np.linalg.norm(values, axis=1) if values.ndim == 2 else values


def scalar_field(mesh, name):
    """(label, nodal values) of the colour map."""
    data = mesh.point_data
    if name and name not in data and name[-2:] in ("_x", "_y", "_z") and name[:-2] in data:
        return name, data[name[:-2]][:, "xyz".index(name[-1])]
    if name:
        if name not in data:
            fail(f"no point array '{name}' in the frame; there are: {', '.join(sorted(data))}")
        return (name if data[name].ndim == 1 else f"|{name}|"), magnitude(data[name])
    if "order" in data:  # the nematic's scalar order S, under its director
        return "scalar order S", data["order"]
    if "velocity" in data:
        return "|v|", magnitude(data["velocity"])
    if "polarity" in data:
        p = data["polarity"]
        return "polarity angle (rad)", np.arctan2(p[:, 1], p[:, 0])
    for k, v in data.items():
        if not k.startswith("unused"):
            return (k if v.ndim == 1 else f"|{k}|"), magnitude(v)
    fail("the frame has no point data")


def arrow_field(mesh):
    for k in ("polarity", "director", "velocity"):
        if k in mesh.point_data:
            return k, mesh.point_data[k]
    return None, None


def quads_to_triangles(quads):
    return np.vstack([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])


# VTK hexahedron faces (vertex ordering of VTK_HEXAHEDRON).
HEX_FACES = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def plane_quads(mesh, axis, value):
    """The quadrilateral faces of hexahedra that lie in the plane x_axis = value."""
    hexes = np.vstack([b.data for b in mesh.cells if b.type == "hexahedron"])
    coord = mesh.points[:, axis]
    span = coord.max() - coord.min()
    if value is None:
        levels = np.unique(np.round(coord, 9))
        value = levels[np.argmin(abs(levels - 0.5 * (coord.min() + coord.max())))]
    on_plane = abs(coord - value) < 1e-7 * max(span, 1e-300)
    quads = []
    for face in HEX_FACES:
        f = hexes[:, face]
        quads.append(f[on_plane[f].all(axis=1)])
    quads = np.vstack(quads)
    if len(quads) == 0:
        fail(f"no mesh faces on the plane {'xyz'[axis]} = {value}: pick a plane of nodes")
    return quads, value


def draw_field(ax, mesh, dim, args, fig):
    label, values = scalar_field(mesh, args.field)
    arrows_name, arrows = arrow_field(mesh)
    if dim == 2:
        quads = np.vstack([b.data for b in mesh.cells if b.type == "quad"])
        u, w = 0, 1
        where = ""
    else:
        axis, value = args.slice_axis, args.slice_value
        quads, value = plane_quads(mesh, axis, value)
        u, w = [a for a in range(3) if a != axis]
        where = f" on {'xyz'[axis]} = {value:.3g}"
    pts = mesh.points
    triangles = quads_to_triangles(quads)
    tri = mtri.Triangulation(pts[:, u], pts[:, w], triangles)
    shading = ax.tripcolor(tri, values, shading="gouraud", cmap="viridis")
    fig.colorbar(shading, ax=ax, shrink=0.85, label=label)
    if arrows is not None:
        used = np.unique(quads)
        xy = pts[used][:, [u, w]]
        # One arrow per cell of a ~24 x 24 grid over the picture; a unit polarity (or the
        # largest velocity) is 0.8 grid cells long.
        spacing = np.ptp(xy, axis=0).max() / 24
        keys = np.floor(xy / spacing).astype(int)
        _, first = np.unique(keys, axis=0, return_index=True)
        chosen = used[first]
        a = arrows[chosen][:, [u, w]]
        unit = 1.0 if arrows_name in ("polarity", "director") else max(np.abs(arrows[used]).max(), 1e-300)
        # A director has no head: it is drawn as a line segment.
        heads = {"headwidth": 0, "headlength": 0, "headaxislength": 0} if arrows_name == "director" else {"headwidth": 3}
        ax.quiver(pts[chosen, u], pts[chosen, w], a[:, 0], a[:, 1], color="white", pivot="mid",
                  angles="xy", scale_units="xy", scale=unit / (0.8 * spacing), width=0.003, **heads)
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[u])
    ax.set_ylabel("xyz"[w])
    arrows_text = f", arrows: {arrows_name}" if arrows is not None else ""
    return f"{label}{where}{arrows_text}"


def draw_surface(ax, mesh, args, fig):
    pts = mesh.points
    # The faces to draw (node index lists); springs and other lines are left out.
    faces = [c for b in mesh.cells if b.type in ("triangle", "quad") or b.type.startswith("polygon") for c in b.data]
    polygons = [pts[c] for c in faces]
    if not polygons:
        fail("the frame has no polygons to draw")
    values, label = None, ""
    cell_data = {k: np.concatenate([np.asarray(x) for x in v]) for k, v in mesh.cell_data.items()}
    names = [args.field] if args.field else ["shape index", "mean curvature", "area"]
    for k in names:
        if k in cell_data and len(cell_data[k]) == len(polygons):
            values, label = magnitude(cell_data[k]), k
            break
        if k in mesh.point_data:
            nodal = magnitude(mesh.point_data[k])
            values = np.array([nodal[c].mean() for c in faces])
            label = k
            break
    if args.field and values is None:
        fail(f"no cell or point array '{args.field}'; cell arrays: {', '.join(sorted(cell_data))}; "
             f"point arrays: {', '.join(sorted(mesh.point_data))}")
    collection = Poly3DCollection(polygons, edgecolor="k", linewidth=0.2)
    if values is not None:
        # Percentiles: the rim of a sheet carries outliers of the discrete curvature.
        norm = matplotlib.colors.Normalize(*np.percentile(values, [2, 98]))
        collection.set_facecolor(plt.cm.viridis(norm(values)))
        mappable = plt.cm.ScalarMappable(norm=norm, cmap="viridis")
        fig.colorbar(mappable, ax=ax, shrink=0.7, label=label)
    else:
        collection.set_facecolor("lightsteelblue")
    ax.add_collection3d(collection)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo).max()
    for set_lim, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_lim(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    return label or "surface"


def read_statistics(run, model):
    # The spring lattice's statistics hold one row per stage; its history is convergence.csv.
    if model == "spring lattice":
        path = os.path.join(run, "convergence.csv")
        if not os.path.exists(path):
            return {}
        rows = list(csv.DictReader(open(path)))
        return {k: np.array([float(r[k]) for r in rows]) for k in (rows[0].keys() if rows else [])}
    path = os.path.join(run, "statistics")
    if not os.path.exists(path):
        return {}
    table = topofem_statistics.read_statistics(path)
    return table if all(len(v) for v in table.values()) else {}


def draw_statistics(ax, run, model):
    s = read_statistics(run, model)
    x_name = next((k for k in ("iteration", "Time", "time", "Step", "Cycle") if k in s), None)
    names = [k for k in HEADLINES.get(model, []) if k in s][:2]
    if x_name is None or not names:
        ax.axis("off")
        return ""
    x = s[x_name]
    ax.plot(x, s[names[0]], color="C0")
    ax.set_xlabel(x_name)
    ax.set_ylabel(names[0], color="C0")
    text = f"{names[0]} {s[names[0]][-1]:.6g}"
    if len(names) > 1:
        twin = ax.twinx()
        # The relaxers' residual falls over decades.
        (twin.semilogy if model == "spring lattice" else twin.plot)(x, s[names[1]], color="C1")
        twin.set_ylabel(names[1], color="C1")
        text += f", {names[1]} {s[names[1]][-1]:.6g}"
    ax.set_title(f"final ({x_name} {x[-1]:.4g}): {text}", fontsize=9)
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    if sys.argv[1:2] == ["--compact"]:  # plot_scene.py --compact IN.png OUT.png
        save_compact(sys.argv[2], sys.argv[3])
        return
    parser.add_argument("run")
    parser.add_argument("out")
    parser.add_argument("--field")
    parser.add_argument("--slice", default="z")
    parser.add_argument("--frame", type=int, default=-1)
    parser.add_argument("--title")
    args = parser.parse_args()
    axis_name, _, value = args.slice.partition("=")
    if axis_name not in ("x", "y", "z"):
        fail(f"--slice {args.slice}: allowed are x, y, z, optionally with =VALUE")
    args.slice_axis, args.slice_value = "xyz".index(axis_name), float(value) if value else None

    prm = scene_parameters(args.run)
    model, dim = prm["Model"]["value"], int(prm["Dimension"]["value"])
    series = frames(args.run)
    if not series:
        # A scene without field output (a scan point, Format = none): its statistics alone.
        if not read_statistics(args.run, model):
            fail(f"{args.run} has none of {', '.join(SERIES)} and no statistics: did the scene run?")
        fig = plt.figure(figsize=(7, 4.8))
        draw_statistics(fig.add_subplot(1, 1, 1), args.run, model)
    else:
        time, path = series[args.frame]
        if model == "spring lattice" and os.path.exists(os.path.join(args.run, "mid_surface.vtp")):
            path = os.path.join(args.run, "mid_surface.vtp")  # the relaxed sheet (frames hold the springs)
        mesh = read_frame(path)
        surface = model in ("vertex model", "spring lattice")
        fig = plt.figure(figsize=(12, 4.8))
        ax = fig.add_subplot(1, 2, 1, projection="3d" if surface else None)
        shown = draw_surface(ax, mesh, args, fig) if surface else draw_field(ax, mesh, dim, args, fig)
        when = "relaxed sheet" if model == "spring lattice" else f"frame at t = {time:.4g}"
        ax.set_title(f"{shown}\n{when}", fontsize=9)
        draw_statistics(fig.add_subplot(1, 2, 2), args.run, model)
    title = args.title or os.path.basename(os.path.realpath(args.run))
    fig.suptitle(f"{title} ({model}, {dim}D)")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    save_compact(tmp, args.out)


def save_compact(source, out):
    """Writes the PNG `source` to `out` with a 256-colour palette (a third of the size; the
    pictures are colour maps and lines), atomically; `source` is removed if it is a temporary."""
    from PIL import Image
    tmp = out + ".palette.png"
    Image.open(source).convert("RGB").quantize(colors=256).save(tmp, optimize=True)
    if source.endswith(".tmp.png"):
        os.remove(source)
    os.replace(tmp, out)


if __name__ == "__main__":
    main()
