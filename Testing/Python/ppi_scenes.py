"""Scenes and helpers shared by the Python tests, the demo and the benchmark.

Import with /usr/bin/python3 after `. build/env.sh`.
"""
import bisect
import os
import time

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

try:
    from partialpreintegration import (vtkPartialPreIntegrationMapper,
                                       vtkPartialPreIntegrationReference)
except ImportError:  # pvpython with the installed plugin only (no Python package)
    vtkPartialPreIntegrationMapper = vtkPartialPreIntegrationReference = None

# Strict image comparison (vtkImageDifference with no per-pixel threshold, no
# shifts, no averaging); VTK's defaults pass flipped and other mappers' images.
IMAGE_THRESHOLD = 1.0


def new_render_window():
    """VTK's default window, or with PPI_CONTEXT=egl|osmesa|auto a headless one
    (osmesa needs LD_PRELOAD=build/lib/libppiGLRedirect.so in Python)."""
    context = os.environ.get("PPI_CONTEXT")
    if not context:
        return vtk.vtkRenderWindow()
    from partialpreintegration import vtkPartialPreIntegrationHeadlessWindow as Headless
    window = Headless.NewRenderWindow(context)
    if window is None:
        raise SystemExit("no render window: " + Headless.GetLastErrorMessage())
    if hasattr(window, "GetContextDescription"):
        print("context:", window.GetContextDescription())
    return window


def wavelet(n=21):
    """VTK's wavelet on an n^3 grid, tetrahedralized: 6 (n-1)^3 tetrahedra."""
    src = vtk.vtkRTAnalyticSource()
    h = n // 2
    src.SetWholeExtent(-h, n - 1 - h, -h, n - 1 - h, -h, n - 1 - h)
    tetra = vtk.vtkDataSetTriangleFilter()
    tetra.SetInputConnection(src.GetOutputPort())
    tetra.Update()
    return tetra.GetOutput()


# ParaView's default colour map, "Cool to Warm" (its preset: Diverging space), over [0, 1]
COOL_TO_WARM = [(0.0, 0.231373, 0.298039, 0.752941), (0.5, 0.865003, 0.865003, 0.865003),
                (1.0, 0.705882, 0.0156863, 0.14902)]


def wavelet_colour_map(nodes, space="RGB", scale="linear", unit_distance=1.0):
    """wavelet_property with its colour function replaced: `nodes` (t, r, g, b)
    over t in [0, 1] mapped onto the wavelet's range 37..277, interpolated in
    colour space `space` ("RGB", "Diverging", "Lab", ...) on scale `scale`
    ("linear" or "log10")."""
    prop = wavelet_property(unit_distance)
    cmap = prop.GetRGBTransferFunction(0)
    cmap.RemoveAllPoints()
    for t, r, g, b in nodes:
        cmap.AddRGBPoint(37 + 240 * t, r, g, b)
    getattr(cmap, "SetColorSpaceTo" + space)()
    if scale == "log10":
        cmap.SetScaleToLog10()
    return prop


def wavelet_property(unit_distance=1.0):
    """The default scene's transfer function (same as Testing/Cxx/ppiTestScenes.h)."""
    prop = vtk.vtkVolumeProperty()
    color = vtk.vtkColorTransferFunction()
    for p in [(37, .10, .20, .90), (130, .20, .90, .90), (180, 1, 1, .30), (277, 1, .10, .05)]:
        color.AddRGBPoint(*p)
    opacity = vtk.vtkPiecewiseFunction()
    for p in [(37, 0), (100, 0), (140, .15), (160, .02), (220, .4), (277, 1)]:
        opacity.AddPoint(*p)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    return prop


class Scene:
    """A render window, renderer and volume around one mapper."""

    def __init__(self, grid, prop, mapper, size=(300, 300)):
        self.window = new_render_window()
        self.window.SetSize(*size)
        self.window.SetMultiSamples(0)
        self.window.OffScreenRenderingOn()
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.window.AddRenderer(self.renderer)
        self.grid, self.prop, self.mapper = grid, prop, mapper
        mapper.SetInputData(grid)
        self.volume = vtk.vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(prop)
        self.renderer.AddVolume(self.volume)
        self.camera = self.renderer.GetActiveCamera()

    def default_view(self, azimuth=30, elevation=20, dolly=1.3):
        cam = self.camera
        cam.SetPosition(0, 0, 1)
        cam.SetFocalPoint(0, 0, 0)
        cam.SetViewUp(0, 1, 0)
        self.renderer.ResetCamera()
        cam.Azimuth(azimuth)
        cam.Elevation(elevation)
        cam.OrthogonalizeViewUp()
        cam.Dolly(dolly)
        self.renderer.ResetCameraClippingRange()

    def render_timed(self, frames=5):
        """First frame time, then the median of `frames` frames (camera nudged)."""
        t = time.perf_counter()
        self.window.Render()
        first = time.perf_counter() - t
        times = []
        for k in range(frames):
            self.camera.Azimuth(1e-3 if k % 2 == 0 else -1e-3)
            t = time.perf_counter()
            self.window.Render()
            times.append(time.perf_counter() - t)
        return first, float(np.median(times))

    def rgb(self):
        """The window's RGB image as uint8 (rows bottom to top)."""
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        img = grab.GetOutput()
        w, h, _ = img.GetDimensions()
        return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, 3).copy(), img

    def float_image(self):
        """Our mapper's last volume-only image, premultiplied float RGBA."""
        arr = vtk.vtkFloatArray()
        if not self.mapper.GetLastImage(self.window, arr):
            raise RuntimeError("no float image")
        w, h = self.mapper.GetLastImageSize()
        return vtk_to_numpy(arr).reshape(h, w, 4).copy()

    def exact(self):
        """The exact reference image for the current camera (premultiplied RGBA)."""
        w, h = self.window.GetSize()
        out = vtk.vtkFloatArray()
        ref = vtkPartialPreIntegrationReference()
        if not ref.Render(self.grid, self.prop, self.camera, w, h, out):
            raise RuntimeError("reference failed")
        return vtk_to_numpy(out).reshape(h, w, 4).copy()


def errors(image, exact):
    """Max and RMS error (RGBA, 0..1) and the share of pixels off by > 1/255."""
    d = np.abs(image.astype(np.float64) - exact)
    return {"max": float(d.max()), "rms": float(np.sqrt((d ** 2).mean())),
            "over_1_255": float((d.max(axis=2) > 1.0 / 255).mean())}


def window_rgba(rgb):
    """uint8 RGB window image over black -> float RGBA comparable with an exact image."""
    c = rgb.astype(np.float64) / 255.0
    return c


def compare_with_baseline(vtk_image, baseline):
    """vtkImageDifference error against a PNG baseline, strict settings."""
    reader = vtk.vtkPNGReader()
    reader.SetFileName(baseline)
    reader.Update()
    diff = vtk.vtkImageDifference()
    diff.SetInputData(vtk_image)
    diff.SetImageData(reader.GetOutput())
    diff.SetThreshold(0)
    diff.AllowShiftOff()
    diff.AveragingOff()
    diff.Update()
    return diff.GetThresholdedError()


def write_png(array, path):
    """Write an HxWx3/4 float (0..1) or uint8 array (rows bottom to top) as PNG."""
    a = np.asarray(array)
    if a.dtype != np.uint8:
        a = np.clip(np.rint(a * 255.0), 0, 255).astype(np.uint8)
    h, w, c = a.shape
    img = vtk.vtkImageData()
    img.SetDimensions(w, h, 1)
    img.GetPointData().SetScalars(numpy_to_vtk(a.reshape(-1, c), deep=True))
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(img)
    writer.Write()


def vector_component_block(blocks=10):
    """VTK's TestProjectedTetrahedraVectorComponent mesh: vtkCellTypeSource's
    tetrahedralized block of blocks^3 unit cubes, with the point arrays of the
    dependent-component scenes (x, y, z the point's coordinates, the block
    [0, 10]^3):
      colour_opacity  (y, x): colour by Y, opacity by X (two_component_property)
      same            (y, y)
      y               y
      rgba_u8         direct RGBA, unsigned char: round(255 (x/10, y/10,
                      1 - z/10, 0.1 + 0.6 x/10 (1 - z/10)))
      rgba_f          the same / 255, float
      rgba_linear     (y/10, 1 - y/10, 0.5, 0.05 + 0.5 y/10), float: a function
                      linear in Y sampled per point"""
    source = vtk.vtkCellTypeSource()
    source.SetCellType(vtk.VTK_TETRA)
    source.SetBlocksDimensions(blocks, blocks, blocks)
    source.Update()
    grid = vtk.vtkUnstructuredGrid()
    grid.DeepCopy(source.GetOutput())
    xyz = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    x, y, z = xyz[:, 0], xyz[:, 1], xyz[:, 2]

    def add(name, values, dtype=np.float64):
        a = numpy_to_vtk(np.ascontiguousarray(values.astype(dtype)), deep=True)
        a.SetName(name)
        grid.GetPointData().AddArray(a)
    add("colour_opacity", np.stack([y, x], axis=1))
    add("same", np.stack([y, y], axis=1))
    add("y", y)
    rgba = np.stack([x / 10, y / 10, 1 - z / 10, 0.1 + 0.6 * x / 10 * (1 - z / 10)], axis=1)
    rgba_u8 = np.round(rgba * 255).astype(np.uint8)
    add("rgba_u8", rgba_u8, np.uint8)
    add("rgba_f", rgba_u8 / 255.0, np.float32)
    add("rgba_linear", np.stack([y / 10, 1 - y / 10, 0.5 + 0 * y, 0.05 + 0.5 * y / 10], axis=1),
        np.float32)
    return grid


def tf_property(color_nodes, opacity_nodes, unit_distance):
    """A volume property from colour nodes (x, r, g, b) and opacity nodes (x, opacity)."""
    prop = vtk.vtkVolumeProperty()
    c = vtk.vtkColorTransferFunction()
    for n in color_nodes:
        c.AddRGBPoint(*n)
    o = vtk.vtkPiecewiseFunction()
    for n in opacity_nodes:
        o.AddPoint(*n)
    prop.SetColor(c)
    prop.SetScalarOpacity(o)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    return prop


def two_component_property(dependent=True):
    """The dependent-component scenes' property (vector_component_block): colour
    of component 0 (Y) and opacity of component 1 (X), both bending inside
    the data, so segments cross nodes of both; unit distance 2;
    IndependentComponents off unless `dependent` is False."""
    prop = tf_property([(0.0, 0.0, 0.0, 0.0), (3.5, 0.9, 0.3, 0.1), (6.5, 0.1, 0.2, 0.9), (10.0, 0.0, 1.0, 0.0)],
                       [(0.0, 0.0), (4.0, 0.8), (7.0, 0.1), (10.0, 0.5)], 2.0)  # both bend inside the data
    prop.SetIndependentComponents(not dependent)
    return prop


def random_mesh(n_points=400, seed=1, scale=1.0):
    """A random Delaunay mesh in the unit cube (points denser near one corner,
    so cells differ in size) with a smooth field s = sin/cos mix in [0, 1]."""
    rng = np.random.default_rng(seed)
    p = rng.random((n_points, 3)) ** 1.5
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    p = np.vstack([p, corners]) * scale
    pts = vtk.vtkPoints()
    for q in p:
        pts.InsertNextPoint(*q)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    delaunay = vtk.vtkDelaunay3D()
    delaunay.SetInputData(poly)
    delaunay.Update()
    grid = vtk.vtkUnstructuredGrid()
    grid.DeepCopy(delaunay.GetOutput())
    x = p / scale
    s = 0.5 + 0.25 * np.sin(3.0 * x[:, 0] + 1.0) * np.cos(2.0 * x[:, 1]) + 0.25 * x[:, 2] ** 2
    arr = vtk.vtkFloatArray()
    arr.SetName("s")
    for v in s:
        arr.InsertNextValue(float(v))
    grid.GetPointData().SetScalars(arr)
    return grid


def peak_property(center=0.5, width=0.01, peak=1.0, unit_distance=0.05):
    """Narrow opacity peak inside cells: 0 outside [center - width, center + width]."""
    prop = vtk.vtkVolumeProperty()
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 0.2, 0.3, 1.0)
    color.AddRGBPoint(center, 1.0, 0.9, 0.2)
    color.AddRGBPoint(1.0, 1.0, 0.1, 0.1)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0.0, 0.0)
    opacity.AddPoint(center - width, 0.0)
    opacity.AddPoint(center, peak)
    opacity.AddPoint(center + width, 0.0)
    opacity.AddPoint(1.0, 0.0)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    return prop


def simple_property(opacity_values=((0.0, 0.3), (1.0, 0.3)), unit_distance=0.5):
    prop = vtk.vtkVolumeProperty()
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 1.0, 0.2, 0.1)
    color.AddRGBPoint(1.0, 0.1, 0.4, 1.0)
    opacity = vtk.vtkPiecewiseFunction()
    for x, o in opacity_values:
        opacity.AddPoint(x, o)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    return prop


def paraview_default_property(grid, array):
    """What ParaView first shows for point array `array` of grid: Cool to
    Warm (Diverging space) over its range (a vector's by Magnitude), the
    default opacity ramp 0 to 1 over the range, a unit distance about the
    mean cell edge (the bounds' diagonal over the cube root of the cell
    count), linear interpolation."""
    values = grid.GetPointData().GetArray(array)
    vector = values.GetNumberOfComponents() > 1
    lo, hi = values.GetRange(-1 if vector else 0)
    prop = vtk.vtkVolumeProperty()
    ctf = vtk.vtkColorTransferFunction()
    for t, r, g, b in COOL_TO_WARM:
        ctf.AddRGBPoint(lo + t * (hi - lo), r, g, b)
    ctf.SetColorSpaceToDiverging()
    if vector:
        ctf.SetVectorModeToMagnitude()
    pwf = vtk.vtkPiecewiseFunction()
    pwf.AddPoint(lo, 0.0)
    pwf.AddPoint(hi, 1.0)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(pwf)
    b = grid.GetBounds()
    diagonal = np.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
    prop.SetScalarOpacityUnitDistance(diagonal / grid.GetNumberOfCells() ** (1 / 3.0))
    prop.SetInterpolationTypeToLinear()
    return prop


def extract_cells(grid, ids):
    """A copy of grid's cells `ids` (a vtkIdList) as a vtkUnstructuredGrid."""
    extract = vtk.vtkExtractCells()
    extract.SetInputData(grid)
    extract.SetCellList(ids)
    extract.Update()
    out = vtk.vtkUnstructuredGrid()
    out.DeepCopy(extract.GetOutput())
    return out


def png_rgb(path):
    """A PNG's RGB as an int array (rows x columns x 3, row 0 at the bottom)."""
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(int)


def nonconvex_mesh(n_points=2000, seed=7):
    """random_mesh with a tunnel carved through it (cells whose centre lies in a
    cylinder along y, for y > 0.25): a non-convex mesh whose rays leave and re-enter."""
    grid = random_mesh(n_points=n_points, seed=seed)
    keep = vtk.vtkIdList()
    centre = [0.0, 0.0, 0.0]
    for c in range(grid.GetNumberOfCells()):
        pts = grid.GetCell(c).GetPoints()
        for k in range(3):
            centre[k] = sum(pts.GetPoint(j)[k] for j in range(4)) / 4.0
        if not ((centre[0] - 0.5) ** 2 + (centre[2] - 0.5) ** 2 < 0.06 and centre[1] > 0.25):
            keep.InsertNextId(c)
    return extract_cells(grid, keep)


def without_cells(grid, fraction, seed=1):
    """grid without a random `fraction` of its cells (one kept at least): holes,
    pockets and loose pieces, rays leaving and entering it again and again."""
    rng = np.random.default_rng(seed)
    kept = np.flatnonzero(rng.random(grid.GetNumberOfCells()) >= fraction)
    keep = vtk.vtkIdList()
    for c in kept if len(kept) else [0]:
        keep.InsertNextId(int(c))
    return extract_cells(grid, keep)


def footprint_edge_distance(grid, camera, width, height, pixels):
    """For each (row, column) in `pixels`: the distance in pixels from the pixel
    centre to the nearest edge of some cell's projected footprint (the 2-D
    convex hull of its corners), for the image the reference renders with
    `camera` at width x height. Where it is below the rasteriser's sub-pixel
    precision the GPU and the exact reference may disagree on whether the
    ray meets that cell (a rasterisation tie)."""
    q = _projected_corners(grid, camera, width, height)
    starts, ends = [], []
    for a in range(4):
        for b in range(a + 1, 4):
            c, d = [k for k in range(4) if k not in (a, b)]
            e = q[:, b] - q[:, a]
            side_c = e[:, 0] * (q[:, c, 1] - q[:, a, 1]) - e[:, 1] * (q[:, c, 0] - q[:, a, 0])
            side_d = e[:, 0] * (q[:, d, 1] - q[:, a, 1]) - e[:, 1] * (q[:, d, 0] - q[:, a, 0])
            hull = side_c * side_d >= 0  # both other corners on one side: a footprint edge
            starts.append(q[hull, a])
            ends.append(q[hull, b])
    a = np.concatenate(starts)
    e = np.concatenate(ends) - a
    ee = np.maximum((e * e).sum(axis=1), 1e-300)
    out = []
    for j, i in pixels:
        p = np.array([i, j], float)
        t = np.clip(((p - a) * e).sum(axis=1) / ee, 0.0, 1.0)
        out.append(float(np.sqrt((((a + t[:, None] * e) - p) ** 2).sum(axis=1)).min()))
    return out


def eye_plane_edge_distance(grid, camera, width, height, pixels):
    """For each (row, column) in `pixels`: the distance in pixels from the pixel
    centre to the nearest projected edge of a cell with a corner behind the eye
    (perspective; the camera inside the mesh). The mapper moves each cell's
    outline out by a margin so that its exact test decides coverage, but not
    for such cells (their footprint is unbounded on the screen): there the
    rasteriser decides, and a pixel centre this close to an edge is a tie.
    An edge with one corner behind the eye projects onto the line through both
    projections (lines stay lines), with both in front onto their segment."""
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    xy, w = _pixels_and_w(grid, camera, width, height)
    cells = conn[(w[conn] <= 0).any(axis=1)]
    out = []
    for j, i in pixels:
        p = np.array([i, j], float)
        best = np.inf
        for a in range(4):
            for b in range(a + 1, 4):
                ia, ib = cells[:, a], cells[:, b]
                front = (w[ia] > 0).astype(int) + (w[ib] > 0)
                keep = front > 0
                A, B = xy[ia[keep]], xy[ib[keep]]
                e = B - A
                t = ((p - A) * e).sum(axis=1) / np.maximum((e * e).sum(axis=1), 1e-300)
                t = np.where(front[keep] == 2, np.clip(t, 0.0, 1.0), t)  # segment, or the whole line
                if len(A):
                    best = min(best, float(np.sqrt((((A + t[:, None] * e) - p) ** 2).sum(axis=1)).min()))
        out.append(best)
    return out


TIE_PIXELS = 1 / 128.0  # an isosurface's edge on a cell face this close to a pixel centre: a tie


def float_errors(img, exact, grid, camera, bound=1 / 1024.0, values=(), overlap=None):
    """Our float image against the exact one, over the pixels both cover: max
    (the worst error that is no tie), rms (all pixels, RGBA), over (pixels over
    `bound` that are no tie), ties, covered. Which rays meet a cell is the
    fragment shader's exact test, so pixels near a footprint edge are no ties;
    ties are the pixels only one image covers and, given the iso values drawn,
    pixels over `bound` where a curve along which an isosurface meets a cell
    face passes within TIE_PIXELS of the centre (the ray meets the surface on
    that face, or grazes it: float and double may disagree on which cell holds
    the crossing, or whether the ray crosses at all; a whole surface layer is
    then counted once more or once less): surface_ties. With `overlap`
    (overlap_pixels(..., entry_ties=True)), max and over leave out those
    pixels; overlap_max is the error there but at entry ties, entry_tie_max
    the error at those, overlap_over and entry_tie_over their pixels over
    `bound`, overlap_rms the rms there."""
    h, w = img.shape[:2]
    diff = img.astype(np.float64) - exact
    d = np.abs(diff).max(axis=2)
    both = (img[..., 3] > 0) & (exact[..., 3] > 0)
    over = both & (d > bound)
    surface = np.zeros_like(over)
    marked = [tuple(p) for p in np.argwhere(over)]
    if marked and len(values):
        for (j, i), dist in zip(marked, isosurface_edge_distance(grid, camera, w, h, values, marked)):
            surface[j, i] = dist < TIE_PIXELS
    tie = surface | ((img[..., 3] > 0) != (exact[..., 3] > 0))
    apart = np.zeros_like(tie) if overlap is None else overlap[0]
    out = {"max": float(d[both & ~tie & ~apart].max(initial=0.0)),
           "rms": float(np.sqrt((diff ** 2).mean())),
           "over": int((over & ~tie & ~apart).sum()), "ties": int(tie.sum()),
           "surface_ties": int(surface.sum()), "covered": int(both.sum())}
    if overlap is not None:
        overlap, tied = overlap
        out["overlap_max"] = float(d[both & overlap & ~tied & ~tie].max(initial=0.0))
        out["overlap_rms"] = float(np.sqrt((diff[overlap] ** 2).mean())) if overlap.any() else 0.0
        out["overlap_pixels"] = int(overlap.sum())
        out["entry_ties"] = int(tied.sum())
        out["entry_tie_max"] = float(d[both & tied & ~tie].max(initial=0.0))
        out["overlap_over"] = int((over & overlap & ~tied & ~tie).sum())
        out["entry_tie_over"] = int((over & tied & ~tie).sum())
    return out


def isosurface_edge_distance(grid, camera, width, height, values, pixels):
    """For each (row, column) in `pixels`: the distance in pixels from the pixel
    centre to the nearest curve (a segment per face) along which the
    isosurface of one of `values` of the point scalars meets a cell face, in
    the image the reference renders with `camera` at width x height."""
    M = _clip_matrix(camera, width, height)
    pts = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    scalars = vtk_to_numpy(grid.GetPointData().GetScalars()).astype(np.float64)
    tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    faces = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]], tets[:, [0, 1, 2]]])
    starts, ends = [], []
    for v in values:
        f = scalars[faces] - v  # faces x 3
        cut = (f.min(axis=1) < 0) & (f.max(axis=1) > 0)
        fc, ids = f[cut], faces[cut]
        ends_on_edges = []
        for a, b in ((0, 1), (1, 2), (2, 0)):
            crosses = fc[:, a] * fc[:, b] < 0
            t = np.where(crosses, fc[:, a] / np.where(crosses, fc[:, a] - fc[:, b], 1.0), np.nan)
            ends_on_edges.append(pts[ids[:, a]] + t[:, None] * (pts[ids[:, b]] - pts[ids[:, a]]))
        e = np.stack(ends_on_edges, axis=1)  # faces x 3 edges x 3, NaN where the edge is not crossed
        ok = ~np.isnan(e[..., 0])
        two = ok.sum(axis=1) == 2  # a corner exactly at the value: the curve ends there (left out)
        first = np.argmax(ok, axis=1)
        second = 2 - np.argmax(ok[:, ::-1], axis=1)
        rows = np.arange(len(e))
        starts.append(e[rows, first][two])
        ends.append(e[rows, second][two])
    a3, b3 = np.concatenate(starts), np.concatenate(ends)

    def project(x):
        h = np.c_[x, np.ones(len(x))] @ M.T
        return (h[:, :2] / h[:, 3:4] + 1.0) * 0.5 * np.array([width, height]) - 0.5
    a, e = project(a3), project(b3) - project(a3)
    ee = np.maximum((e * e).sum(axis=1), 1e-300)
    out = []
    for j, i in pixels:
        p = np.array([i, j], float)
        t = np.clip(((p - a) * e).sum(axis=1) / ee, 0.0, 1.0)
        out.append(float(np.sqrt((((a + t[:, None] * e) - p) ** 2).sum(axis=1)).min(initial=np.inf)))
    return out


def set_isosurfaces(prop, values):
    """The volume property's iso values (GetIsoSurfaceValues)."""
    contours = prop.GetIsoSurfaceValues()
    contours.SetNumberOfContours(len(values))
    for k, v in enumerate(values):
        contours.SetValue(k, v)


def surface_actor(source, colour=(0.9, 0.9, 0.9), opacity=1.0, lit=True):
    """An actor drawing a polydata source in one colour (unlit: exactly that
    colour), the surfaces the tests put in or around a volume."""
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetOpacity(opacity)
    if not lit:
        actor.GetProperty().LightingOff()
    return actor


def sphere_source(centre, radius):
    src = vtk.vtkSphereSource()
    src.SetCenter(*centre)
    src.SetRadius(radius)
    src.SetThetaResolution(48)
    src.SetPhiResolution(48)
    return src


def contour_actor(grid, values, prop, opacity=0.5):
    """What a user draws today for isosurfaces in a volume: vtkContourFilter
    polygons of `values`, coloured by the volume's colour function, translucent."""
    contour = vtk.vtkContourFilter()
    contour.SetInputData(grid)
    for k, v in enumerate(values):
        contour.SetValue(k, v)
    contour.ComputeNormalsOff()
    contour.ComputeScalarsOn()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(contour.GetOutputPort())
    mapper.SetLookupTable(prop.GetRGBTransferFunction(0))
    mapper.UseLookupTableScalarRangeOn()
    mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetOpacity(opacity)
    actor.GetProperty().LightingOff()
    return actor
def _colour_at(ctf, x, rgb):
    """The colour function's continuous value at x: vtkColorTransferFunction's
    GetTable (not virtual), which a vtkDiscretizableColorTransferFunction does
    not override, so it is the function under the bands (as VTK's GPU ray
    caster samples it), in the function's colour space and scale."""
    ctf.GetTable(x, x, 1, rgb)
    return rgb


class _Tabulated:
    """f(x) from one dense GetTable call per interval between nodes, linear in
    the function's parameter between the samples. For Lab/CIEDE2000, whose
    every GetTable call first builds the shortest path between the two node
    colours (about 0.1 s), so that a point evaluation per sample is too slow."""

    def __init__(self, ctf, to_u, samples=1 << 14):
        self.ctf, self.to_u = ctf, to_u
        node = [0.0] * 6
        self.nodes = []
        for i in range(ctf.GetSize()):
            ctf.GetNodeValue(i, node)
            self.nodes.append(node[0])
        self.tables = {}
        self.samples = samples

    def __call__(self, x, rgb):
        nodes = self.nodes
        if x <= nodes[0] or x >= nodes[-1] or x in nodes:
            return _colour_at(self.ctf, x, rgb)
        j = bisect.bisect_right(nodes, x)
        a, b = nodes[j - 1], nodes[j]
        if j not in self.tables:
            table = [0.0] * (3 * (self.samples + 1))
            self.ctf.GetTable(a, b, self.samples + 1, table)
            self.tables[j] = np.array(table).reshape(-1, 3)
        table = self.tables[j]
        ua, ub = self.to_u(a), self.to_u(b)
        t = (self.to_u(x) - ua) / (ub - ua) * self.samples
        k = min(int(t), self.samples - 1)
        w = t - k
        v = (1 - w) * table[k] + w * table[k + 1]
        rgb[0], rgb[1], rgb[2] = float(v[0]), float(v[1]), float(v[2])
        return rgb


def continuous_property(prop, data_range, colour_tolerance=5e-6, opacity_tolerance=2e-7,
                        grid=16):
    """The truth for prop's continuous transfer function over data_range: a new
    property whose colour is an RGB, linear-scale vtkColorTransferFunction and
    whose opacity is a plain vtkPiecewiseFunction, both with nodes sampled from
    prop's own evaluation (colour: vtkColorTransferFunction::GetTable, the
    continuous function in its colour space and scale, also under the bands of
    a discretized function; opacity: vtkPiecewiseFunction::GetValue, midpoint,
    sharpness and log scale included, clamped to [0, 1]). The exact reference
    integrates that piecewise-linear function node by node, so its image is
    the integral of prop's function to within the interpolation error below.

    Sampling, independent of the mapper's conversion: a uniform grid of `grid`
    steps over the range in the function's parameter (log10 x for a log
    scale), plus every node of both functions; each step is bisected until the
    straight line between its ends (linear in x, as the reference integrates
    it) is within colour_tolerance (each channel) and opacity_tolerance of the
    function at 7 interior points, or until it is as narrow as the doubles
    allow (a jump: a step colour, sharpness 1). A Lab/CIEDE2000 function is
    evaluated through one table of 16385 samples per interval between its
    nodes (each GetTable call first finds the CIEDE2000 path, about 0.1 s);
    the table's error, measured at 12 points against GetTable, is added to
    stats["colour"]. Returns (property, stats):
    stats["nodes"], stats["jumps"], stats["colour"] and stats["opacity"] (the
    largest deviations accepted) and stats["bound"](length, unit) (see
    truth_error_bound)."""
    ctf = prop.GetRGBTransferFunction(0)
    pwf = prop.GetScalarOpacity(0)
    lo, hi = float(data_range[0]), float(data_range[1])
    log = lo > 0 and (ctf.GetScale() == vtk.VTK_CTF_LOG10 or bool(pwf.GetUseLogScale()))
    to_u = np.log10 if log else (lambda x: x)
    from_u = (lambda u: 10.0 ** u) if log else (lambda u: u)
    if ctf.GetColorSpace() == vtk.VTK_CTF_LAB_CIEDE2000:
        # its tables are uniform in the colour function's own parameter
        colour_log = ctf.GetScale() == vtk.VTK_CTF_LOG10 and ctf.GetRange()[0] > 0
        colour = _Tabulated(ctf, np.log10 if colour_log else (lambda x: x))
    else:
        colour = lambda x, rgb: _colour_at(ctf, x, rgb)  # noqa: E731
    rgb = [0.0] * 3

    def f(x):
        colour(x, rgb)
        return np.array([rgb[0], rgb[1], rgb[2], min(1.0, max(0.0, pwf.GetValue(x)))])

    breaks = {lo, hi}
    node = [0.0] * 6
    for i in range(ctf.GetSize()):
        ctf.GetNodeValue(i, node)
        breaks.add(node[0])
    breaks.update(ctf.GetRange())
    node = [0.0] * 4
    for i in range(pwf.GetSize()):
        pwf.GetNodeValue(i, node)
        breaks.add(node[0])
    breaks = sorted(b for b in breaks if lo <= b <= hi)
    tol = np.array([colour_tolerance] * 3 + [opacity_tolerance])
    out = [(lo, f(lo))]
    stats = {"jumps": 0, "colour": 0.0, "opacity": 0.0}

    def refine(a, fa, b, fb):
        stack = [(a, fa, b, fb)]
        while stack:
            a, fa, b, fb = stack.pop()
            ua, ub = to_u(a), to_u(b)
            dev = np.zeros(4)
            for k in range(1, 8):
                x = from_u(ua + (ub - ua) * k / 8.0)
                if a < x < b:
                    w = (x - a) / (b - a)
                    dev = np.maximum(dev, np.abs(f(x) - ((1 - w) * fa + w * fb)))
            m = from_u(0.5 * (ua + ub))
            if not (a < m < b):  # adjacent doubles: a jump if the ends differ
                stats["jumps"] += int((np.abs(fb - fa) > tol).any())
                out.append((b, fb))
                continue
            if (dev <= tol).all():
                stats["colour"] = max(stats["colour"], float(dev[:3].max()))
                stats["opacity"] = max(stats["opacity"], float(dev[3]))
                out.append((b, fb))
                continue
            fm = f(m)
            stack.append((m, fm, b, fb))  # popped second: nodes stay in order
            stack.append((a, fa, m, fm))

    ulo, uhi = to_u(lo), to_u(hi)
    for a, b in zip(breaks[:-1], breaks[1:]):
        ua, ub = to_u(a), to_u(b)
        n = max(1, int(np.ceil(grid * (ub - ua) / (uhi - ulo))))
        xs = [a] + [from_u(ua + (ub - ua) * k / n) for k in range(1, n)] + [b]
        for p, q in zip(xs[:-1], xs[1:]):
            if q > p:
                refine(p, out[-1][1], q, f(q))
    if isinstance(colour, _Tabulated):
        # the tables' own error, at points between their samples
        rng = np.random.default_rng(0)
        exact, tabulated = [0.0] * 3, [0.0] * 3
        for x in from_u(rng.uniform(to_u(lo), to_u(hi), 12)):
            _colour_at(ctf, x, exact)
            colour(x, tabulated)
            stats["colour"] = max(stats["colour"], colour_tolerance +
                                  max(abs(p - q) for p, q in zip(exact, tabulated)))
    truth = vtk.vtkVolumeProperty()
    c = vtk.vtkColorTransferFunction()  # RGB, linear, clamped: the nodes as they are
    c.AllowDuplicateScalarsOn()  # (they are not: the bulk insertion needs it)
    c.AddRGBPoints(numpy_to_vtk(np.array([x for x, _ in out]), deep=True),
                   numpy_to_vtk(np.array([v[:3] for _, v in out]), deep=True))
    o = vtk.vtkPiecewiseFunction()
    o.FillFromDataPointer(len(out), [t for x, v in out for t in (x, v[3])])
    truth.SetColor(c)
    truth.SetScalarOpacity(o)
    truth.SetScalarOpacityUnitDistance(prop.GetScalarOpacityUnitDistance())
    truth.SetInterpolationTypeToLinear()
    truth.ShadeOff()
    stats["nodes"] = len(out)
    stats["bound"] = lambda length, unit: truth_error_bound(stats["colour"], stats["opacity"],
                                                            length, unit)
    return truth, stats


def truth_error_bound(colour_error, opacity_error, length, unit):
    """How far an image of a function within colour_error and opacity_error of
    another (every scalar) can be from that other's image, rays at most
    `length` long in the volume, tau = opacity / unit: the premultiplied colour
    is the integral of c tau T (T the transmittance), a weighted mean of c with
    weights summing to the alpha (<= 1), so a colour error moves it by at most
    colour_error; tau moves by at most opacity_error / unit, its integral along
    the ray, D, by at most opacity_error * length / unit, which moves the alpha
    (1 - exp(-integral)) by at most D and the colour by at most 2 D."""
    return colour_error + 2.0 * opacity_error * length / unit


def exact_image(scene, prop, array=None):
    """The exact reference image of scene's grid and camera with `prop` (e.g.
    continuous_property's truth) instead of the scene's property."""
    w, h = scene.window.GetSize()
    out = vtk.vtkFloatArray()
    ref = vtkPartialPreIntegrationReference()
    if array:
        ref.SetArrayName(array)
    if not ref.Render(scene.grid, prop, scene.camera, w, h, out):
        raise RuntimeError("reference failed")
    return vtk_to_numpy(out).reshape(h, w, 4).copy()
def tetrahedralize_grid(shape):
    """Tetrahedra of a structured grid of ni x nj x nk points (ids in C order,
    k fastest): each hexahedron split into 6 tetrahedra around its 000-111
    diagonal (Kuhn), conforming across hexahedra. An (n, 4) array of ids."""
    ni, nj, nk = shape
    base = np.arange(ni * nj * nk).reshape(ni, nj, nk)[:-1, :-1, :-1].ravel()
    step = np.array([nj * nk, nk, 1])
    tets = []
    for a, b, c in [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]:
        v1 = base + step[a]
        v2 = v1 + step[b]
        tets.append(np.stack([base, v1, v2, v2 + step[c]], axis=1))
    return np.concatenate(tets)


def grid_from_arrays(points, tets, scalars):
    """A vtkUnstructuredGrid of tetrahedra from numpy arrays, point scalars 's'."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    grid = vtk.vtkUnstructuredGrid()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    grid.SetPoints(pts)
    cells = vtk.vtkCellArray()
    conn = numpy_to_vtkIdTypeArray(np.ascontiguousarray(tets.ravel(), dtype=np.int64), deep=True)
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64), deep=True)
    cells.SetData(offsets, conn)
    grid.SetCells(vtk.VTK_TETRA, cells)
    arr = numpy_to_vtk(np.ascontiguousarray(scalars, dtype=np.float32), deep=True)
    arr.SetName("s")
    grid.GetPointData().SetScalars(arr)
    return grid


def signed_volumes(grid):
    """Six times the signed volume of each tetrahedron (negative: inverted)."""
    p = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    t = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    e1, e2, e3 = (p[t[:, k]] - p[t[:, 0]] for k in (1, 2, 3))
    return np.einsum("ij,ij->i", e1, np.cross(e2, e3))


def folded_shell(shape="U", nu=60, nv=12, nw=2, thickness=0.05, gap=0.01, width=1.0, arm=1.0,
                 jitter=0.25, inverted=0.0, seed=1):
    """A thin slab (nw cells thick, nu along, nv across) bent in the x-z plane
    into a U (two arms joined by a half circle) or an S (three arms joined by
    two half circles), `gap` between the arms: a mesh crushed and folded onto
    itself, whose rays leave it and re-enter. The slab is tetrahedralized flat
    (6 tetrahedra per hexahedron, nodes denser along the bends, each
    node moved at random by up to `jitter` of a cell inside the slab, so the
    cells are irregular, not cospherical), every cell positively oriented,
    then bent (no cell inverted). `inverted`: that fraction of the
    interior nodes is pushed across the next layer of nodes along the
    thickness, turning cells inside out (negative volume: signed_volumes) and
    making them overlap their neighbours, as in a crushed simulation result.
    The field is smooth in the slab's own (material) coordinates, in [0.15, 0.85]."""
    rng = np.random.default_rng(seed)
    bends = {"U": [1], "S": [1, -1]}[shape]
    radius = 0.5 * (gap + thickness)
    total = arm + len(bends) * (np.pi * radius + arm)
    # centre line: its tangent's angle phi(s), integrated finely
    fine = np.linspace(0.0, total, 20001)
    phi = np.zeros_like(fine)
    start = arm
    for sign in bends:
        phi += sign * np.clip((fine - start) / radius, 0.0, np.pi)
        start += np.pi * radius + arm
    step = fine[1] - fine[0]
    cx, cz = (np.concatenate([[0.0], np.cumsum(0.5 * (f(phi[1:]) + f(phi[:-1])) * step)])
              for f in (np.cos, np.sin))
    # nodes along the slab denser in the bends (8 times at least, 10 cells per
    # bend at least): the bending inverts no cell
    arms, length = len(bends) + 1, np.pi * radius
    if nu <= 10 * len(bends):
        raise ValueError("folded_shell: nu must exceed 10 per bend")
    dense = max(8.0, 10.0 * arms * arm / (length * (nu - 10 * len(bends))))
    bend = np.abs(np.gradient(phi, step)) > 0
    near = np.abs(fine[:, None] - fine[bend][None, ::50]).min(axis=1)  # distance to a bend
    density = 1.0 + (dense - 1.0) * np.exp(-near / (2.0 * radius))
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * step)])
    along = np.interp(np.linspace(0.0, cdf[-1], nu + 1), cdf, fine)
    I, J, K = np.meshgrid(np.arange(nu + 1), np.arange(nv + 1), np.arange(nw + 1), indexing="ij")
    flat = np.stack([along[I], J * (width / nv), K * (thickness / nw)], axis=-1)
    gaps = np.diff(along)
    spacing = np.minimum(np.r_[gaps[0], gaps], np.r_[gaps, gaps[-1]])  # the smaller cell beside each node
    cell = np.stack([spacing[I], np.full(I.shape, width / nv), np.full(I.shape, thickness / nw)], axis=-1)
    move = rng.uniform(-jitter, jitter, flat.shape) * cell
    move[..., 0] *= (I > 0) & (I < nu)
    move[..., 1] *= (J > 0) & (J < nv)
    move[..., 2] *= (K > 0) & (K < nw)
    tets = tetrahedralize_grid((nu + 1, nv + 1, nw + 1))
    volumes = lambda p: np.einsum("ij,ij->i", p[tets[:, 1]] - p[tets[:, 0]],
                                  np.cross(p[tets[:, 2]] - p[tets[:, 0]], p[tets[:, 3]] - p[tets[:, 0]]))
    flip = volumes(flat.reshape(-1, 3)) < 0  # the hexahedra's handedness
    tets[flip] = tets[flip][:, [0, 2, 1, 3]]

    def bent(f):
        u, v, w = f[..., 0], f[..., 1], f[..., 2] - 0.5 * thickness
        x0, z0, ph = (np.interp(u, fine, a) for a in (cx, cz, phi))
        return np.stack([x0 - w * np.sin(ph), v, z0 + w * np.cos(ph)], axis=-1).reshape(-1, 3)
    for _ in range(20):  # no jitter at the nodes of a cell the jitter or the bending inverts
        bad = np.unique(tets[volumes(bent(flat + move)) <= 0])
        if len(bad) == 0:
            break
        move.reshape(-1, 3)[bad] = 0.0
    flat = flat + move
    if (volumes(bent(flat)) <= 0).any():
        raise ValueError("folded_shell: the bending inverts cells (more nodes along the slab)")
    if inverted > 0:
        interior = (I > 0) & (I < nu) & (J > 0) & (J < nv) & (K > 0) & (K < nw)
        pick = interior & (rng.random(interior.shape) < inverted)
        toward = np.where(K < 0.5 * nw, 1.0, -1.0)  # towards the middle: it stays in the slab
        flat[..., 2] += pick * toward * cell[..., 2] * rng.uniform(1.2, 1.6, interior.shape)
    pts = bent(flat)
    u, v, w = flat[..., 0], flat[..., 1], flat[..., 2] / thickness - 0.5
    s = (0.5 + 0.25 * np.sin(3 * np.pi * u / total) * np.cos(np.pi * v / width) + 0.2 * w).reshape(-1)
    return grid_from_arrays(pts, tets, s)


def folded_property(thickness=0.05):
    """A translucent map for the folded shells: every arm shows through."""
    prop = vtk.vtkVolumeProperty()
    color = vtk.vtkColorTransferFunction()
    for p in [(0.2, 0.1, 0.2, 0.9), (0.5, 0.9, 0.9, 0.3), (0.8, 0.9, 0.1, 0.1)]:
        color.AddRGBPoint(*p)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0.2, 0.1)
    opacity.AddPoint(0.8, 0.6)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(thickness)
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    return prop


def _projected_corners(grid, camera, width, height):
    """Each tetrahedron's corners in pixels (cells x 4 x 2), pixel centres at integers."""
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray())
    if grid.GetCells().GetOffsetsArray().GetNumberOfTuples() - 1 != len(conn) // 4:
        raise ValueError("tetrahedra only")
    return _pixels_and_w(grid, camera, width, height)[0][conn.reshape(-1, 4)]


def _clip_matrix(camera, width, height):
    """The camera's model-to-clip matrix for a width x height image (numpy 4x4)."""
    m = camera.GetCompositeProjectionTransformMatrix(width / float(height), -1, 1)
    return np.array([[m.GetElement(r, c) for c in range(4)] for r in range(4)])


def _pixels_and_w(grid, camera, width, height):
    """Each point in pixels (points x 2, pixel centres at integers) and its clip
    w (behind the eye where w <= 0; its pixels are then the mirrored projection)."""
    pts = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    h = np.c_[pts, np.ones(len(pts))] @ _clip_matrix(camera, width, height).T
    w = h[:, 3]
    xy = (h[:, :2] / np.where(w == 0, 1e-300, w)[:, None] + 1.0) * 0.5 * np.array([width, height]) - 0.5
    return xy, w


def overlap_pixels(grid, camera, width, height, entry_ties=False):
    """Pixels whose ray crosses two cells that overlap along it (segments
    sharing more than a point: cells inverted or folded over each other). Each
    cell's segment on each ray through a pixel centre is intersected exactly
    as the reference does (barycentric half-spaces). With entry_ties, also the
    pixels where two overlapping segments begin at the same point (a cell
    folded over its neighbour, entered through their shared face): there the
    reference's order of the two is left to rounding."""
    M = _clip_matrix(camera, width, height)
    inv = np.linalg.inv(M)
    pts = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    q = _projected_corners(grid, camera, width, height)
    lo = np.maximum(np.ceil(q.min(axis=1)).astype(np.int64), 0)
    hi = np.minimum(np.floor(q.max(axis=1)).astype(np.int64), [width - 1, height - 1])
    # barycentric half-spaces of each cell: beta = G x + g
    p = pts[tets]
    T = np.stack([p[:, k] - p[:, 0] for k in (1, 2, 3)], axis=2)  # columns e1 e2 e3
    ok = np.abs(np.linalg.det(T)) > 0
    Ti = np.zeros_like(T)
    Ti[ok] = np.linalg.inv(T[ok])
    span = np.maximum(hi - lo + 1, 0)
    count = np.where(ok & (span > 0).all(axis=1), span[:, 0] * span[:, 1], 0)
    cell = np.repeat(np.arange(len(tets)), count)
    k = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    px = lo[cell, 0] + k % span[cell, 0]
    py = lo[cell, 1] + k // span[cell, 0]
    ndc = np.stack([2.0 * (px + 0.5) / width - 1.0, 2.0 * (py + 0.5) / height - 1.0], axis=1)
    near = np.c_[ndc, -np.ones(len(ndc)), np.ones(len(ndc))] @ inv.T
    far = np.c_[ndc, np.ones(len(ndc)), np.ones(len(ndc))] @ inv.T
    o = near[:, :3] / near[:, 3:]
    d = far[:, :3] / far[:, 3:] - o
    # beta_1..3 = Ti (x - p0), beta_0 = 1 - sum
    A = np.einsum("nij,nj->ni", Ti[cell], o - p[cell, 0])
    B = np.einsum("nij,nj->ni", Ti[cell], d)
    A = np.c_[1.0 - A.sum(axis=1), A]
    B = np.c_[-B.sum(axis=1), B]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -A / B
        tin = np.where(B > 0, t, -np.inf).max(axis=1)
        tout = np.where(B < 0, t, np.inf).min(axis=1)
        inside = ((B != 0) | (A >= 0)).all(axis=1)
    tin, tout = np.maximum(tin, 0.0), np.minimum(tout, 1.0)
    hit = inside & (tout > tin)
    pix = (py * width + px)[hit]
    tin, tout = tin[hit], tout[hit]
    order = np.lexsort((tin, pix))
    pix, tin, tout = pix[order], tin[order], tout[order]
    # the farthest exit so far within each pixel's run of segments
    reach = np.maximum.accumulate(tout + 2.0 * np.searchsorted(np.unique(pix), pix))
    reach -= 2.0 * np.searchsorted(np.unique(pix), pix)
    same = np.r_[False, pix[1:] == pix[:-1]]
    over = same & (tin < np.r_[0.0, reach[:-1]] - 1e-9)
    mask = np.zeros(width * height, bool)
    mask[pix[over]] = True
    if not entry_ties:
        return mask.reshape(height, width)
    tied = np.zeros(width * height, bool)
    tied[pix[over & (tin - np.r_[0.0, tin[:-1]] < 1e-9)]] = True
    return mask.reshape(height, width), tied.reshape(height, width)
