#!/usr/bin/env python3
"""Rendered 3D view of a TopoFEM run (VTK, offscreen): the 3D pictures of doc/scenes.md.

  render_3d.py OUTPUT_DIR OUT.png [--field NAME] [--frame K] [--cut AXIS] [--title T]
               [--size W H] [--no-streamlines]

Reads the last frame (or frame K) of the run's time series (solution.pvd, tissue.pvd or
relaxation.pvd; .vtu, .pvtu or .vtp frames) with VTK's own readers and draws, from an oblique
camera:
- 3D fields (active fluid, nematic, Stokes): the domain cut open by the plane through its centre
  normal to AXIS (default y), its surface coloured by a scalar
  (default |v|, else |polarity|; --field picks a point array, its magnitude for vectors, or a
  component such as polarity_z), arrows of the polarity (or director) on the cut plane, velocity
  streamlines through the domain, and the domain's edges;
- surfaces (vertex model, spring lattice): the polygons with their edges, coloured by a cell
  or point array (default: shape index, else the first array), and polarity arrows if written.
A scalar bar, the frame's time and the title are drawn on the image.

Rendering needs an X display; without one the script runs itself again under `xvfb-run`
(Debian's xvfb, installed by scripts/setup). Needs Debian's /usr/bin/python3 with
python3-vtk9.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

SERIES = ["solution.pvd", "tissue.pvd", "relaxation.pvd"]
BACKGROUND = (1.0, 1.0, 1.0)
TEXT = (0.1, 0.1, 0.1)


def fail(message):
    sys.exit(f"render_3d.py: {message}")


def ensure_display():
    """Re-run under xvfb-run when no X display is there (VTK's Debian build renders through X)."""
    if os.environ.get("DISPLAY") or os.environ.get("TOPOFEM_RENDER_UNDER_XVFB"):
        return
    if shutil.which("xvfb-run") is None:
        fail("no X display and no xvfb-run: install Debian's xvfb (scripts/setup) "
             "or run with DISPLAY set")
    env = dict(os.environ, TOPOFEM_RENDER_UNDER_XVFB="1")
    command = ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24", sys.executable] + sys.argv
    sys.exit(subprocess.call(command, env=env))


def frames(run):
    """(time, path) of every frame of the run's time series, in order."""
    for name in SERIES:
        pvd = os.path.join(run, name)
        if os.path.exists(pvd):
            out = []
            for d in ET.parse(pvd).getroot().iter("DataSet"):
                out.append((float(d.get("timestep", "nan")), os.path.join(run, d.get("file"))))
            if not out:
                fail(f"{pvd} lists no frame")
            return out
    fail(f"{run} has none of {', '.join(SERIES)}: is it the output directory of a finished run?")


def read(path):
    import vtk
    readers = {".vtu": vtk.vtkXMLUnstructuredGridReader, ".pvtu": vtk.vtkXMLPUnstructuredGridReader,
               ".vtp": vtk.vtkXMLPolyDataReader, ".pvtp": vtk.vtkXMLPPolyDataReader}
    ext = os.path.splitext(path)[1]
    if ext not in readers:
        fail(f"cannot read {path}: the frames must be one of {', '.join(readers)}")
    if not os.path.exists(path):
        fail(f"the frame {path} named by the .pvd does not exist")
    reader = readers[ext]()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() == 0:
        fail(f"{path} holds no points")
    return data


def is_volume(data):
    """True if the frame has 3D cells (a fluid field), False for a surface (polygons)."""
    for i in range(min(data.GetNumberOfCells(), 64)):
        if data.GetCell(i).GetCellDimension() == 3:
            return True
    return False


def pick_array(data, name, preferred):
    """(association 'point'|'cell', array name, component or -1 for magnitude, label)."""
    fields = {"point": data.GetPointData(), "cell": data.GetCellData()}

    def find(n):
        for where, fd in fields.items():
            if fd.GetArray(n) is not None:
                return where, fd.GetArray(n)
        return None, None

    def entry(where, array, component=-1):
        n = array.GetName()
        if array.GetNumberOfComponents() == 1:
            return where, n, 0, n
        if component >= 0:
            return where, n, component, f"{n}_{'xyz'[component]}"
        return where, n, -1, f"|{n}|"

    if name:
        where, array = find(name)
        if array is not None:
            return entry(where, array)
        if name[-2:] in ("_x", "_y", "_z"):
            where, array = find(name[:-2])
            if array is not None:
                return entry(where, array, "xyz".index(name[-1]))
        names = sorted(fields["point"].GetArrayName(i) for i in range(fields["point"].GetNumberOfArrays()))
        names += sorted(fields["cell"].GetArrayName(i) for i in range(fields["cell"].GetNumberOfArrays()))
        fail(f"no array '{name}' in the frame; there are: {', '.join(names)}")
    for n in preferred:
        where, array = find(n)
        if array is not None:
            return entry(where, array)
    for where, fd in fields.items():
        for i in range(fd.GetNumberOfArrays()):
            if not fd.GetArrayName(i).startswith("unused"):
                return entry(where, fd.GetArray(i))
    fail("the frame has no point or cell data to colour by")


def colour_mapper(mapper, data, choice):
    """Colours the mapper's input by the chosen array (viridis); returns the lookup table."""
    import vtk
    where, name, component, _ = choice
    fd = data.GetPointData() if where == "point" else data.GetCellData()
    array = fd.GetArray(name)
    lo, hi = array.GetRange(component)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        fail(f"the array '{name}' holds non-finite values")
    if hi <= lo:
        hi = lo + max(abs(lo), 1.0) * 1e-6
    lut = vtk.vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    for i in range(256):
        lut.SetTableValue(i, *viridis(i / 255.0), 1.0)
    lut.SetRange(lo, hi)
    if component < 0:
        lut.SetVectorModeToMagnitude()
    else:
        lut.SetVectorModeToComponent()
        lut.SetVectorComponent(component)
    lut.Build()
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(lo, hi)
    mapper.ScalarVisibilityOn()
    if where == "point":
        mapper.SetScalarModeToUsePointFieldData()
    else:
        mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(name)
    mapper.SetColorModeToMapScalars()
    return lut


# A coarse viridis table (matplotlib's colour map at 9 stops), linearly interpolated.
VIRIDIS = [(0.267, 0.005, 0.329), (0.283, 0.141, 0.458), (0.254, 0.265, 0.530), (0.207, 0.372, 0.553),
           (0.164, 0.471, 0.558), (0.128, 0.567, 0.551), (0.135, 0.659, 0.518), (0.267, 0.749, 0.441),
           (0.478, 0.821, 0.318), (0.741, 0.873, 0.150), (0.993, 0.906, 0.144)]


def viridis(s):
    x = min(max(s, 0.0), 1.0) * (len(VIRIDIS) - 1)
    i = min(int(x), len(VIRIDIS) - 2)
    f = x - i
    return tuple((1 - f) * a + f * b for a, b in zip(VIRIDIS[i], VIRIDIS[i + 1]))


def arrows(source, vector_name, scale, max_points, colour):
    """An actor of arrows along a point vector array, on at most max_points of source's points."""
    import vtk
    mask = vtk.vtkMaskPoints()
    mask.SetInputData(source)
    mask.SetMaximumNumberOfPoints(max_points)
    mask.RandomModeOn()
    mask.SetRandomModeType(2)  # stratified: evenly spread
    mask.SetRandomSeed(1)      # the same picture every time
    mask.GenerateVerticesOff()
    mask.Update()
    masked = mask.GetOutput()
    masked.GetPointData().SetActiveVectors(vector_name)
    arrow = vtk.vtkArrowSource()
    arrow.SetTipResolution(12)
    arrow.SetShaftResolution(12)
    glyph = vtk.vtkGlyph3D()
    glyph.SetInputData(masked)
    glyph.SetVectorModeToUseVector()
    glyph.SetScaleModeToScaleByVector()
    glyph.SetScaleFactor(scale)
    glyph.OrientOn()
    # Centre each arrow on its point (a director has no head-tail sense).
    centred = vtk.vtkTransform()
    centred.Translate(-0.5, 0, 0)
    arrow_tf = vtk.vtkTransformPolyDataFilter()
    arrow_tf.SetTransform(centred)
    arrow_tf.SetInputConnection(arrow.GetOutputPort())
    glyph.SetSourceConnection(arrow_tf.GetOutputPort())
    return plain_actor(glyph.GetOutputPort(), colour)


def plain_actor(port, colour):
    """An actor of one colour for the polydata of a pipeline's output port."""
    import vtk
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(port)
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    return actor


def max_norm(data, name):
    array = data.GetPointData().GetArray(name)
    if array is None or array.GetNumberOfComponents() != 3:
        return 0.0
    return array.GetRange(-1)[1]


def merged_points(data):
    """The unstructured grid with coincident points merged: deal.II writes every cell (and each
    of its sub-cells) with its own copies of the shared nodes, which would make every interior
    face look like a boundary."""
    import numpy as np
    import vtk
    from vtk.util import numpy_support as ns
    points = ns.vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    bounds = data.GetBounds()
    size = max(bounds[2 * i + 1] - bounds[2 * i] for i in range(3)) or 1.0
    keys = np.round((points - points.min(axis=0)) / (1e-9 * size)).astype(np.int64)
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    merged = vtk.vtkUnstructuredGrid()
    new_points = vtk.vtkPoints()
    new_points.SetData(ns.numpy_to_vtk(np.ascontiguousarray(points[first]), deep=True))
    merged.SetPoints(new_points)
    cells = data.GetCells()
    offsets = ns.vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
    connectivity = inverse[ns.vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)]
    array = vtk.vtkCellArray()
    array.SetData(ns.numpy_to_vtkIdTypeArray(np.ascontiguousarray(offsets), deep=True),
                  ns.numpy_to_vtkIdTypeArray(np.ascontiguousarray(connectivity), deep=True))
    types = vtk.vtkUnsignedCharArray()
    types.DeepCopy(data.GetCellTypesArray())
    merged.SetCells(types, array)
    point_data = data.GetPointData()
    for i in range(point_data.GetNumberOfArrays()):
        values = ns.vtk_to_numpy(point_data.GetArray(i))
        copy = ns.numpy_to_vtk(np.ascontiguousarray(values[first]), deep=True)
        copy.SetName(point_data.GetArrayName(i))
        merged.GetPointData().AddArray(copy)
    return merged


def volume_scene(renderer, data, choice, axis, streamlines):
    """Cut-open domain coloured by the chosen scalar, director arrows on the cut, streamlines."""
    import vtk
    data = merged_points(data)
    bounds = data.GetBounds()
    centre = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
    extent = [bounds[2 * i + 1] - bounds[2 * i] for i in range(3)]
    size = max(extent)
    normal = [0.0, 0.0, 0.0]
    normal[axis] = 1.0

    # The half of the domain on the far side of the cut (the camera looks at the cut face).
    plane = vtk.vtkPlane()
    plane.SetOrigin(centre)
    plane.SetNormal(normal)
    clip = vtk.vtkClipDataSet()
    clip.SetInputData(data)
    clip.SetClipFunction(plane)
    clip.Update()
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(clip.GetOutputPort())
    surface.Update()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    lut = colour_mapper(mapper, surface.GetOutput(), choice)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)

    # The domain's edges (rims, corners), so that the shape of the cut-away half stays readable.
    boundary = vtk.vtkDataSetSurfaceFilter()
    boundary.SetInputData(data)
    edges = vtk.vtkFeatureEdges()
    edges.SetInputConnection(boundary.GetOutputPort())
    edges.BoundaryEdgesOn()
    edges.FeatureEdgesOn()
    edges.SetFeatureAngle(40)
    edges.NonManifoldEdgesOff()
    edges.ManifoldEdgesOff()
    edges.ColoringOff()
    edge_actor = plain_actor(edges.GetOutputPort(), (0.25, 0.25, 0.25))
    edge_actor.GetProperty().SetLineWidth(1.5)
    renderer.AddActor(edge_actor)

    # Director arrows on the cut plane.
    director = next((n for n in ("polarity", "director") if max_norm(data, n) > 0), None)
    if director:
        cutter = vtk.vtkCutter()
        cutter.SetInputData(data)
        cutter.SetCutFunction(plane)
        cutter.Update()
        spacing = size / 14
        renderer.AddActor(arrows(cutter.GetOutput(), director, 0.8 * spacing / max(max_norm(data, director), 1e-300),
                                 220, (0.95, 0.95, 0.95)))

    # Velocity streamlines through the half that is cut away (seeded there; they run on
    # through the whole domain), so that the flow is seen in 3D in front of the cut face.
    vmax = max_norm(data, "velocity")
    if streamlines and vmax > 0:
        data.GetPointData().SetActiveVectors("velocity")
        # A grid of seeds on the plane halfway between the cut and the near wall.
        u, w = [i for i in range(3) if i != axis]
        offset = [c - 0.25 * extent[axis] * n for c, n in zip(centre, normal)]

        def corner(du, dw):
            x = list(offset)
            x[u] += du * 0.45 * extent[u]
            x[w] += dw * 0.45 * extent[w]
            return x
        seeds = vtk.vtkPlaneSource()
        seeds.SetOrigin(corner(-1, -1))
        seeds.SetPoint1(corner(1, -1))
        seeds.SetPoint2(corner(-1, 1))
        ratio = extent[u] / max(extent[w], 1e-300)
        seeds.SetResolution(max(2, round(6 * math.sqrt(ratio))), max(2, round(6 / math.sqrt(ratio))))
        tracer = vtk.vtkStreamTracer()
        tracer.SetInputData(data)
        tracer.SetSourceConnection(seeds.GetOutputPort())
        tracer.SetMaximumPropagation(2 * size)
        tracer.SetIntegrationDirectionToBoth()
        tracer.SetIntegratorTypeToRungeKutta45()
        tracer.SetInitialIntegrationStep(0.2)
        tracer.SetComputeVorticity(False)
        tubes = vtk.vtkTubeFilter()
        tubes.SetInputConnection(tracer.GetOutputPort())
        tubes.SetRadius(size / 400)
        tubes.SetNumberOfSides(8)
        renderer.AddActor(plain_actor(tubes.GetOutputPort(), (0.85, 0.25, 0.15)))
    return lut, normal


def surface_scene(renderer, data, choice):
    """The tissue or sheet: polygons with edges, coloured by the chosen array, polarity arrows."""
    import vtk
    geometry = vtk.vtkDataSetSurfaceFilter()
    geometry.SetInputData(data)
    geometry.Update()
    surface = geometry.GetOutput()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(surface)
    lut = colour_mapper(mapper, surface, choice)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.15, 0.15, 0.15)
    actor.GetProperty().SetLineWidth(1.0)
    renderer.AddActor(actor)
    bounds = surface.GetBounds()
    size = max(bounds[2 * i + 1] - bounds[2 * i] for i in range(3))
    for where, fd in (("point", surface.GetPointData()), ("cell", surface.GetCellData())):
        array = fd.GetArray("polarity")
        if array is None or array.GetNumberOfComponents() != 3 or array.GetRange(-1)[1] == 0:
            continue
        source = surface
        if where == "cell":
            centres = vtk.vtkCellCenters()
            centres.SetInputData(surface)
            centres.Update()
            source = centres.GetOutput()
        renderer.AddActor(arrows(source, "polarity", 0.06 * size / array.GetRange(-1)[1], 2000, (0.95, 0.3, 0.2)))
        break
    return lut, None


def render(args):
    import vtk
    series = frames(args.run)
    index = args.frame if args.frame is not None else len(series) - 1
    if not -len(series) <= index < len(series):
        fail(f"frame {args.frame} does not exist: the run has {len(series)} frames")
    time, path = series[index]
    data = read(path)
    volume = is_volume(data)
    preferred = (["velocity", "polarity", "director", "pressure"] if volume
                 else ["shape index", "area", "polarity"])
    choice = pick_array(data, args.field, preferred)

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(*BACKGROUND)
    if volume:
        axis = "xyz".index(args.cut) if args.cut else 1
        lut, normal = volume_scene(renderer, data, choice, axis, not args.no_streamlines)
    else:
        lut, normal = surface_scene(renderer, data, choice)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle(choice[3])
    bar.SetNumberOfLabels(5)
    bar.SetWidth(0.08)
    bar.SetHeight(0.6)
    bar.SetPosition(0.88, 0.2)
    bar.UnconstrainedFontSizeOn()
    for prop in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        prop.SetColor(*TEXT)
        prop.SetFontSize(16)
        prop.ItalicOff()
        prop.ShadowOff()
    bar.GetLabelTextProperty().BoldOff()
    renderer.AddActor2D(bar)

    caption = f"{args.title}\n" if args.title else ""
    caption += f"{choice[3]}" + (f"; cut normal to {'xyz'[normal.index(1.0)]}" if normal else "")
    caption += f"; t = {time:g}" if math.isfinite(time) else ""
    text = vtk.vtkTextActor()
    text.SetInput(caption)
    text.GetTextProperty().SetColor(*TEXT)
    text.GetTextProperty().SetFontSize(18)
    text.SetPosition(12, args.size[1] - 60)
    renderer.AddActor2D(text)

    axes = vtk.vtkAxesActor()
    axes.SetShaftTypeToCylinder()
    for caption_actor in (axes.GetXAxisCaptionActor2D(), axes.GetYAxisCaptionActor2D(),
                          axes.GetZAxisCaptionActor2D()):
        caption_actor.GetCaptionTextProperty().SetColor(*TEXT)
        caption_actor.GetCaptionTextProperty().ShadowOff()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*args.size)
    window.SetMultiSamples(8)
    window.AddRenderer(renderer)
    orientation = vtk.vtkOrientationMarkerWidget()
    orientation.SetOrientationMarker(axes)
    interactor = vtk.vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    orientation.SetInteractor(interactor)
    orientation.SetViewport(0.0, 0.0, 0.14, 0.2)
    orientation.SetEnabled(1)
    orientation.InteractiveOff()

    camera = renderer.GetActiveCamera()
    bounds = data.GetBounds()
    centre = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
    camera.SetFocalPoint(centre)
    # Oblique view from the cut side (the clip keeps the half on the + side of the normal, so the
    # camera looks from the - side at the cut face), elevated, with z up.
    if normal:
        eye = [-n for n in normal]
    else:
        eye = [1.0, -1.0, 0.0]
    eye = [e + d for e, d in zip(eye, (0.55, -0.35, 0.55))]
    camera.SetPosition([c + e for c, e in zip(centre, eye)])
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    camera.Zoom(0.95 if volume else 1.25)
    light = vtk.vtkLightKit()
    light.AddLightsToRenderer(renderer)
    window.Render()

    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    out = os.path.abspath(args.out)
    tmp = out + ".tmp.png"
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(tmp)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    os.replace(tmp, out)  # no half-written picture
    print(f"render_3d.py: {out} ({os.path.basename(path)}, {choice[3]})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", help="the run's output directory")
    parser.add_argument("out", help="the PNG to write")
    parser.add_argument("--field", help="point or cell array to colour by (a vector's magnitude, or NAME_x)")
    parser.add_argument("--frame", type=int, help="frame index (default: the last; negative counts from the end)")
    parser.add_argument("--cut", choices=["x", "y", "z"], help="normal of the cut through a 3D domain (default y)")
    parser.add_argument("--title", default="", help="caption line above the field's name")
    parser.add_argument("--size", type=int, nargs=2, default=[1000, 750], metavar=("W", "H"))
    parser.add_argument("--no-streamlines", action="store_true", help="leave out the velocity streamlines")
    args = parser.parse_args()
    if not os.path.isdir(args.run):
        fail(f"{args.run} is not a directory")
    ensure_display()
    render(args)


if __name__ == "__main__":
    main()
