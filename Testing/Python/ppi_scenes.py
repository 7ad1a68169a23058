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
    extract = vtk.vtkExtractCells()
    extract.SetInputData(grid)
    extract.SetCellList(keep)
    extract.Update()
    out = vtk.vtkUnstructuredGrid()
    out.DeepCopy(extract.GetOutput())
    return out


def footprint_edge_distance(grid, camera, width, height, pixels):
    """For each (row, column) in `pixels`: the distance in pixels from the pixel
    centre to the nearest edge of some cell's projected footprint (the 2-D
    convex hull of its corners), for the image the reference renders with
    `camera` at width x height. Where it is below the rasteriser's sub-pixel
    precision the GPU and the exact reference may disagree on whether the
    ray meets that cell (a rasterisation tie)."""
    m = camera.GetCompositeProjectionTransformMatrix(width / float(height), -1, 1)
    M = np.array([[m.GetElement(r, c) for c in range(4)] for r in range(4)])
    pts = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    h = np.c_[pts, np.ones(len(pts))] @ M.T
    xy = (h[:, :2] / h[:, 3:4] + 1.0) * 0.5 * np.array([width, height]) - 0.5
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray())
    offsets = vtk_to_numpy(grid.GetCells().GetOffsetsArray())
    tets = conn.reshape(-1, 4) if len(offsets) - 1 == len(conn) // 4 else None
    if tets is None:
        raise ValueError("footprint_edge_distance: tetrahedra only")
    q = xy[tets]  # cells x 4 corners x 2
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


TIE_PIXELS = 1 / 128.0  # a cell's footprint edge this close to a pixel centre: a rasterisation tie


def float_errors(img, exact, grid, camera, bound=1 / 1024.0, values=()):
    """Our float image against the exact one: the worst error over the pixels
    both cover that are no tie, and the ties: pixels only one covers, and
    pixels over `bound` where a cell's footprint edge passes within TIE_PIXELS
    of the centre (the rasteriser and the exact intersection may then disagree
    on that cell) or, given the iso values drawn, where a curve along which an
    isosurface meets a cell face does (the ray meets the surface on that face,
    or grazes it there: float and double may disagree on which cell holds the
    crossing, or whether the ray crosses at all; a whole surface layer is then
    counted once more or once less)."""
    h, w = img.shape[:2]
    both = (img[..., 3] > 0) & (exact[..., 3] > 0)
    d = np.abs(img.astype(np.float64) - exact).max(axis=2)
    over = both & (d > bound)
    marked = [tuple(p) for p in np.argwhere(over)]
    near = np.zeros_like(over)
    surface = np.zeros_like(over)
    if marked:
        for (j, i), dist in zip(marked, footprint_edge_distance(grid, camera, w, h, marked)):
            near[j, i] = dist < TIE_PIXELS
        if len(values):
            for (j, i), dist in zip(marked, isosurface_edge_distance(grid, camera, w, h, values, marked)):
                surface[j, i] = dist < TIE_PIXELS and not near[j, i]
    return {"max": float(d[both & ~near & ~surface].max(initial=0.0)),
            "ties": int(((img[..., 3] > 0) != (exact[..., 3] > 0)).sum() + near.sum() + surface.sum()),
            "surface_ties": int(surface.sum()), "covered": int(both.sum())}


def isosurface_edge_distance(grid, camera, width, height, values, pixels):
    """For each (row, column) in `pixels`: the distance in pixels from the pixel
    centre to the nearest curve (a segment per face) along which the
    isosurface of one of `values` of the point scalars meets a cell face, in
    the image the reference renders with `camera` at width x height."""
    m = camera.GetCompositeProjectionTransformMatrix(width / float(height), -1, 1)
    M = np.array([[m.GetElement(r, c) for c in range(4)] for r in range(4)])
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
