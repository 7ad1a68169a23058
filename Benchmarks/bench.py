"""The speed/accuracy benchmark (make bench, make bench-quick).

Every renderer sees the same grid, camera, window, transfer function and unit
distance, black background, no multisampling, in one run; errors are measured
against the exact CPU reference (vtkPartialPreIntegrationReference). Writes
OUT/results.json (schema in README.md), OUT/results.md, OUT/trade.png (error
against frame time) and OUT/<scene>.png (exact | ours | VTK's | difference).

With the real data, also an isosurface through Blunt Fin's flow drawn in the
volume (ours, against the exact reference, and against what a user does
without it: contour polygons over VTK's projected tetrahedra): OUT/isosurface.json,
isosurface.md and isosurface_bluntfin.png (--isosurface-only: that alone).

--quick runs only the built-in scenes at small sizes and exits non-zero if a
fact that must always hold fails (never a timing):
  * partial pre-integration's error is below the Average mode's on the
    extreme scenes;
  * partial pre-integration is within 1/1024 of exact (float) on every built-in scene
    with a Psi table of at least 512.
"""
import argparse
import json
import os
import platform
import re
import sys
import time

import numpy as np
import vtk

import ppi_scenes as S
from bench_report import colormap_markdown, isosurface_markdown, markdown, replot, trade_plot  # noqa: F401
from ppi_check import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.environ.get("PPI_DATA_DIR", os.path.join(HERE, "..", "..", "shared", "data"))


# ---------------------------------------------------------------- scenes
tf_property = S.tf_property  # (its home is ppi_scenes)


def single_tet(scalars):
    pts = vtk.vtkPoints()
    for p in [(0, 0, 0), (1, 0.1, 0), (0.2, 1, 0.1), (0.3, 0.3, 1)]:
        pts.InsertNextPoint(p)
    g = vtk.vtkUnstructuredGrid()
    g.SetPoints(pts)
    g.InsertNextCell(vtk.VTK_TETRA, 4, [0, 1, 2, 3])
    a = vtk.vtkFloatArray()
    a.SetName("s")
    for s in scalars:
        a.InsertNextValue(s)
    g.GetPointData().SetScalars(a)
    return g


def tetrahedralize(data):
    tf = vtk.vtkDataSetTriangleFilter()
    tf.SetInputData(data)
    tf.TetrahedraOnlyOn()
    tf.Update()
    g = vtk.vtkUnstructuredGrid()
    g.DeepCopy(tf.GetOutput())
    return g


def plot3d(data, xyz, q):
    r = vtk.vtkMultiBlockPLOT3DReader()
    r.SetXYZFileName(os.path.join(data, xyz))
    r.SetQFileName(os.path.join(data, q))
    r.BinaryFileOn()
    r.MultiGridOff()
    r.SetScalarFunctionNumber(100)
    r.Update()
    return tetrahedralize(r.GetOutput().GetBlock(0))


def spx(data):
    text = open(os.path.join(data, "spx.inp")).read()
    fixed = os.path.join(os.environ.get("TMPDIR", "/tmp"), "ppi_spx_fixed.inp")
    open(fixed, "w").write(text.replace("\n1 1 \ndensity,\n", "\n1 1\ndensity, none\n"))
    r = vtk.vtkAVSucdReader()
    r.SetFileName(fixed)
    r.Update()
    g = vtk.vtkUnstructuredGrid()
    g.DeepCopy(r.GetOutput())
    g.GetPointData().SetActiveScalars("density")
    return g


def disk(data):
    r = vtk.vtkExodusIIReader()
    r.SetFileName(os.path.join(data, "disk_out_ref.ex2"))
    r.UpdateInformation()
    r.SetAllArrayStatus(vtk.vtkExodusIIReader.NODAL, 1)
    r.Update()
    g = tetrahedralize(r.GetOutput().GetBlock(0).GetBlock(0))
    g.GetPointData().SetActiveScalars("Temp")
    return g


def COOL_WARM(lo, hi):
    """ParaView's Cool to Warm nodes over [lo, hi] (as nodes of an RGB function)."""
    return [(lo + t * (hi - lo), r, g, b) for t, r, g, b in S.COOL_TO_WARM]


def dependent_block(array):
    """TestDependentComponents' scene (ppi_scenes.vector_component_block) with
    `array` as the point scalars every renderer and the reference read."""
    grid = S.vector_component_block()
    grid.GetPointData().SetActiveScalars(array)
    return grid


# what renders dependent components: ours and VTK's projected tetrahedra (its
# Map2DependentComponents / Map4DependentComponents)
DEPENDENT_RENDERERS = ("ours partial pre-integration", "ours exact", "ours average",
                       "VTK projected tetrahedra")


def scenes(data, quick):
    """(name, builder, property builder, view (azimuth, elevation, dolly), size,
    extreme?, the renderers it runs (None: all))"""
    out = []
    red_blue = [(0, 1, 0, 0), (1, 0, 0, 1)]
    out.append(("tet_extreme", lambda: single_tet([0, 1, 0.5, 0.2]),
                lambda: tf_property(red_blue, [(0, 0.2), (1, 1.0)], 1e-3), (35, 25, 1.0), 128, True, None))
    out.append(("tet_thin", lambda: single_tet([0, 1, 0.5, 0.2]),
                lambda: tf_property(red_blue, [(0, 0.2), (1, 1.0)], 1e3), (35, 25, 1.0), 128, True, None))
    n = 1500 if quick else 2000
    mesh = {}

    def delaunay():
        if "g" not in mesh:
            mesh["g"] = S.random_mesh(n_points=n, seed=7)
        return mesh["g"]
    out.append(("delaunay", delaunay,
                lambda: tf_property([(0, 0.1, 0.2, 0.9), (0.5, 0.9, 0.9, 0.3), (1, 0.9, 0.1, 0.1)],
                                    [(0, 0.0), (1, 0.8)], 0.1), (30, 20, 1.1), 160 if quick else 400, False, None))
    out.append(("nonconvex", lambda: S.nonconvex_mesh(n_points=n, seed=7),
                lambda: tf_property([(0, 0.1, 0.2, 0.9), (0.5, 0.9, 0.9, 0.3), (1, 0.9, 0.1, 0.1)],
                                    [(0, 0.1), (1, 0.9)], 0.05), (60, 15, 1.1), 160 if quick else 400, False, None))
    out.append(("delaunay_peak", delaunay,
                lambda: S.peak_property(center=0.55, width=0.01, unit_distance=0.05), (30, 20, 1.1),
                160 if quick else 400, False, None))
    # dependent components on VTK's TestProjectedTetrahedraVectorComponent scene
    # (TestDependentComponents): 2 components (colour of Y, opacity of X), and
    # direct RGBA of unsigned char
    side = 160 if quick else 400
    out.append(("dependent_2_components", lambda: dependent_block("colour_opacity"),
                S.two_component_property, (35, 25, 1.2), side, False, DEPENDENT_RENDERERS))
    out.append(("dependent_rgba_u8", lambda: dependent_block("rgba_u8"),
                S.two_component_property, (35, 25, 1.2), side, False, DEPENDENT_RENDERERS))
    if quick:
        return out
    if not os.path.isdir(data):
        print("no data directory %s: real datasets skipped" % data)
        return out
    out.append(("bluntfin", lambda: plot3d(data, "bluntfinxyz.bin", "bluntfinq.bin"),
                lambda: tf_property(COOL_WARM(0.19, 4.98),
                                    [(0.2, 0), (0.87, 0.01), (1.3, 0.15), (2.6, 0.6), (5.0, 1.0)], 0.61),
                (40, 25, 1.2), 512, False, None))
    out.append(("combustor", lambda: plot3d(data, "combxyz.bin", "combq.bin"),
                lambda: tf_property(COOL_WARM(0.198, 0.711), [(0.2, 0), (0.28, 0.02), (0.40, 0.2), (0.71, 0.9)], 1.59),
                (30, 20, 1.2), 512, False, None))
    out.append(("spx", lambda: spx(data),
                lambda: tf_property(COOL_WARM(0.2, 1.0), [(0.2, 0.01), (0.44, 0.1), (1.0, 0.8)], 1.31),
                (30, 20, 1.2), 512, False, None))
    out.append(("disk_out_ref", lambda: disk(data),
                lambda: tf_property(COOL_WARM(293.15, 913.15), [(293, 0), (355, 0.05), (913, 0.8)], 2.59),
                (30, 20, 1.2), 512, False, None))
    return out


# ---------------------------------------------------------------- renderers
def ours(mode, table=512, split=True, sort=2, sample_distance=1.0):
    def make():
        m = S.vtkPartialPreIntegrationMapper()
        m.SetIntegrationMode(mode)
        m.SetPsiTableSize(table)
        m.SetSplitAtTransferFunctionNodes(split)
        m.SetDepthSortMode(sort)
        m.SetImageSampleDistance(sample_distance)
        return m
    return make


def vtk_pt():
    return vtk.vtkOpenGLProjectedTetrahedraMapper()


def vtk_raycast(integrator):
    def make():
        m = vtk.vtkUnstructuredGridVolumeRayCastMapper()
        m.SetRayIntegrator(integrator())
        return m
    return make


def renderer_list(quick):
    r = [("ours partial pre-integration", {"mode": "partial", "table": 512}, ours(1)),
         ("ours exact", {"mode": "exact"}, ours(2)),
         ("ours average", {"mode": "average"}, ours(0)),
         ("ours partial, no split", {"mode": "partial", "split": False}, ours(1, split=False)),
         ("ours partial, centroid sort", {"mode": "partial", "sort": "centroid"}, ours(1, sort=0)),
         ("ours partial, power sort", {"mode": "partial", "sort": "power"}, ours(1, sort=1)),
         ("ours exact, no split", {"mode": "exact", "split": False}, ours(2, split=False)),
         ("ours partial, image sample distance 2 (interactive)", {"mode": "partial", "sample_distance": 2},
          ours(1, sample_distance=2.0))]
    for n in (64, 128, 256, 1024):
        r.append(("ours partial table %d" % n, {"mode": "partial", "table": n}, ours(1, table=n)))
    r.append(("VTK projected tetrahedra", {}, vtk_pt))
    if not quick:
        r.append(("VTK ray cast + partial pre-integration", {}, vtk_raycast(vtk.vtkUnstructuredGridPartialPreIntegration)))
        r.append(("VTK ray cast + linear integrator", {}, vtk_raycast(vtk.vtkUnstructuredGridLinearRayIntegrator)))
        r.append(("VTK ZSweep", {}, vtk.vtkUnstructuredGridVolumeZSweepMapper))
        r.append(("ParaView Resample To Image (128^3)", {}, "resample"))
    return r


def resample_mapper(grid):
    """ParaView's "Resample To Image": resample to a 128^3 image, GPU ray cast it."""
    resample = vtk.vtkResampleToImage()
    resample.SetInputDataObject(grid)
    resample.SetSamplingDimensions(128, 128, 128)
    mapper = vtk.vtkOpenGLGPUVolumeRayCastMapper()
    mapper.SetInputConnection(resample.GetOutputPort())
    mapper._keep = resample
    return mapper


def use_mapper(sc, mapper, grid):
    """Swap the scene's mapper (one window per scene: X servers limit connections)."""
    old = sc.mapper
    if mapper.GetInputAlgorithm() is None and mapper.GetNumberOfInputConnections(0) == 0:
        mapper.SetInputData(grid)
    sc.volume.SetMapper(mapper)
    sc.mapper = mapper
    if old is not None and old is not mapper:
        old.ReleaseGraphicsResources(sc.window)


def gl_renderer_string():
    w = S.new_render_window()
    w.OffScreenRenderingOn()
    w.SetSize(8, 8)
    w.Render()
    m = re.search(r"OpenGL renderer string:\s*(.*)", w.ReportCapabilities())
    return m.group(1).strip() if m else "unknown"


# ---------------------------------------------------------------- measurement
TIE_PIXELS = 1 / 128.0  # a cell's footprint edge this close to a pixel centre: a rasterisation tie


def worst_pixels(img, exact, grid, camera):
    """How many pixels are off by more than 1/1024 in float, and where the
    worst one is: its position, error and whether a cell's footprint edge
    passes within TIE_PIXELS of its centre (where, before coverage became the
    fragment shader's exact test, the rasteriser and the exact intersection
    could disagree on that cell); also the worst error over the pixels away
    from such edges (of the 50 worst)."""
    d = np.abs(img.astype(np.float64) - exact).max(axis=2)
    over = int((d > 1 / 1024.0).sum())
    order = np.argsort(d.ravel())[::-1][:50]
    h, w = d.shape
    pixels = [divmod(int(k), w) for k in order if d.ravel()[k] > 1 / 1024.0]
    dist = S.footprint_edge_distance(grid, camera, w, h, pixels) if pixels else []
    j, i = divmod(int(order[0]), w)
    worst = {"x": i, "y": j, "error": float(d[j, i]),
             "footprint_edge_px": dist[0] if dist else None,
             "kind": ("at a footprint edge (within 1/128 px)" if dist and dist[0] < TIE_PIXELS
                      else "interior" if exact[j, i, 3] > 0 else "outside the exact footprint")}
    untied = [float(d[p]) for p, e in zip(pixels, dist) if e >= TIE_PIXELS]
    if not untied:  # every pixel over the bound (of the 50 worst) is a tie
        untied = [float(d[d <= 1 / 1024.0].max(initial=0.0)) if over <= len(pixels) else float(d[pixels[-1]])]
    return {"pixels_over_1_1024": over, "worst_pixel": worst, "max_without_ties": max(untied)}


def measure_scene(name, grid, prop, view, size, renderers, frames, outdir):
    w = h = size
    print("\n== %s: %d tetrahedra, %dx%d" % (name, grid.GetNumberOfCells(), w, h), flush=True)
    base = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(w, h))
    base.default_view(*view)
    t = time.perf_counter()
    exact = base.exact()
    exact_s = time.perf_counter() - t
    view_camera = vtk.vtkCamera()
    view_camera.DeepCopy(base.camera)
    print("   exact reference: %.2f s" % exact_s, flush=True)
    rows = []
    images = {"exact": exact[..., :3]}
    for rname, options, make in renderers:
        heavy = "ZSweep" in rname or "ray cast" in rname
        if heavy and grid.GetNumberOfCells() * w * h > 2.0e5 * 512 * 512:
            print("   %-40s skipped (too slow here)" % rname, flush=True)
            continue
        sc = base
        use_mapper(sc, resample_mapper(grid) if make == "resample" else make(), grid)
        sc.camera.DeepCopy(view_camera)
        first, median = sc.render_timed(frames if not heavy else 2)
        sc.camera.DeepCopy(view_camera)
        sc.window.Render()
        rgb, _ = sc.rgb()
        err = S.errors(S.window_rgba(rgb), exact[..., :3])
        row = {"renderer": rname, "options": options, "first_frame_s": first, "median_frame_s": median,
               "frames": frames if not heavy else 2, "error_8bit_rgb": err}
        if rname.startswith("ours"):
            if options.get("sample_distance", 1) == 1:  # a coarser float image has another size
                img = sc.float_image()
                row["error_float_rgba"] = S.errors(img, exact)
                row["error_float_rgba"].update(worst_pixels(img, exact, grid, view_camera))
            row["gpu_bytes"] = int(sc.mapper.GetGPUMemoryBytes())
            row["split_used"] = bool(sc.mapper.GetLastRenderSplit())
        rows.append(row)
        images[rname] = rgb.astype(np.float64) / 255.0
        print("   %-40s first %7.3f s  median %7.3f s  max %.4f  rms %.5f  >1/255 %5.1f%%%s" % (
            rname, first, median, err["max"], err["rms"], 100 * err["over_1_255"],
            ("  float max %.5f, %d px > 1/1024, worst (%d, %d) %s" % (
                row["error_float_rgba"]["max"], row["error_float_rgba"]["pixels_over_1_1024"],
                row["error_float_rgba"]["worst_pixel"]["x"], row["error_float_rgba"]["worst_pixel"]["y"],
                row["error_float_rgba"]["worst_pixel"]["kind"])) if "error_float_rgba" in row else ""),
            flush=True)
    # exact | ours | VTK's PT | |ours - exact| x 10
    panels = [images["exact"], images.get("ours partial pre-integration", images["exact"]),
              images.get("VTK projected tetrahedra", images["exact"])]
    diff = np.clip(10 * np.abs(panels[1] - panels[0]), 0, 1)
    strip = np.concatenate(panels + [diff], axis=1)
    S.write_png(strip, os.path.join(outdir, "%s.png" % name))
    return {"name": name, "tets": grid.GetNumberOfCells(), "size": [w, h], "exact_seconds": exact_s,
            "renderers": rows}


def colormap_maps(quick):
    """(label, colour nodes as (t, r, g, b) over [0, 1], colour space, scale): the
    smooth RGB maps of 4..256 nodes, and ParaView's default Cool to Warm in its
    Diverging space and on a log10 scale, each beside the same nodes in RGB on
    a linear scale (what the colour space and the scale cost)."""
    maps = []
    for nodes in ([4, 256] if quick else [4, 16, 64, 256]):
        ts = [i / (nodes - 1.0) for i in range(nodes)]
        maps.append(("smooth RGB", [(t, 0.27 + 0.7 * t * t, 0.1 + 0.8 * np.sin(1.5 * t),
                                     0.33 + 0.3 * np.cos(3 * t)) for t in ts], "RGB", "linear"))
    maps += [("Cool to Warm, its nodes in RGB", S.COOL_TO_WARM, "RGB", "linear"),
             ("Cool to Warm (Diverging)", S.COOL_TO_WARM, "Diverging", "linear"),
             ("Cool to Warm nodes in RGB, log10", S.COOL_TO_WARM, "RGB", "log10"),
             ("Cool to Warm (Diverging), log10", S.COOL_TO_WARM, "Diverging", "log10")]
    return maps


def colormap_series(frames, quick):
    """Colour maps as ParaView's presets have them, on the wavelet at 1024x768 with its
    opacity function: frame time (ours and VTK's projected tetrahedra, the same run),
    the pieces ours draws (cells cut by the nodes where the function bends: what a
    non-RGB space or a log scale costs), and the error of both against the exact
    integral of the continuous function (ppi_scenes.continuous_property, within
    1e-4 in colour: 8-bit errors are what is compared)."""
    out = []
    n = 13 if quick else 26
    grid = S.wavelet(n)
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    for label, nodes, space, scale in colormap_maps(quick):
        prop = S.wavelet_colour_map(nodes, space, scale)
        sc = S.Scene(grid, prop, ours(1)(), size=(256, 192) if quick else (1024, 768))
        sc.default_view()
        truth, stats = S.continuous_property(prop, (lo, hi), colour_tolerance=1e-4,
                                             opacity_tolerance=1e-5)
        t = time.perf_counter()
        exact = S.exact_image(sc, truth)
        exact_s = time.perf_counter() - t
        for rname, make in [("ours partial pre-integration", ours(1)), ("VTK projected tetrahedra", vtk_pt)]:
            use_mapper(sc, make(), grid)
            sc.default_view()
            first, median = sc.render_timed(frames)
            rgb, _ = sc.rgb()
            row = {"renderer": rname, "tets": grid.GetNumberOfCells(), "map": label,
                   "colour_space": space, "scale": scale, "colour_nodes": len(nodes),
                   "first_frame_s": first, "median_frame_s": median,
                   "error_8bit_rgb": S.errors(S.window_rgba(rgb), exact[..., :3]),
                   "truth_nodes": stats["nodes"], "exact_seconds": exact_s}
            if rname.startswith("ours"):
                row["pieces"] = int(sc.mapper.GetNumberOfPiecesRendered())
                row["cells"] = int(sc.mapper.GetNumberOfCellsRendered())
                row["error_float_rgba"] = S.errors(sc.float_image(), exact)
            out.append(row)
            print("   %-34s %3d nodes %-30s first %.3f s  median %.3f s  max %.4f %s" % (
                label, len(nodes), rname, first, median, row["error_8bit_rgb"]["max"],
                ("pieces %d" % row["pieces"]) if "pieces" in row else ""), flush=True)
        use_mapper(sc, ours(0)(), grid)
        del sc
    return out


def frame_profile(sc):
    """Where our frame goes: the mapper's phases (prepare, sort, pieces, draw,
    composite; seconds), waiting for the GPU after each, medians of 3 frames."""
    m = sc.mapper
    m.ProfileFramesOn()
    profiles = []
    for k in range(3):
        sc.camera.Azimuth(1e-3 if k % 2 == 0 else -1e-3)
        sc.window.Render()
        profiles.append(m.GetLastFrameProfile())
    m.ProfileFramesOff()
    return dict(zip(["prepare", "sort", "pieces", "draw", "composite"],
                    [float(x) for x in np.median(profiles, axis=0)]))


def scaling(frames, quick):
    """Frame time against the number of tetrahedra (wavelet refined) and against image size."""
    out = {"tets": [], "image": []}
    sizes = [13, 26] if quick else [13, 26, 41, 56, 70, 75]
    prop = S.wavelet_property(unit_distance=1.0)
    for n in sizes:
        grid = S.wavelet(n)
        # scale the transfer function's unit distance with the cell size so images stay alike
        prop.SetScalarOpacityUnitDistance(20.0 / (n - 1))
        sc = S.Scene(grid, prop, ours(1)(), size=(1024, 768) if not quick else (256, 192))
        sc.volume.SetScale(20.0 / (n - 1))  # the same box at every resolution
        for rname, make in [("ours partial pre-integration", ours(1)), ("ours average", ours(0)),
                            ("VTK projected tetrahedra", vtk_pt)]:
            use_mapper(sc, make(), grid)
            sc.default_view()
            first, median = sc.render_timed(frames)
            row = {"renderer": rname, "tets": grid.GetNumberOfCells(), "first_frame_s": first,
                   "median_frame_s": median, "tets_per_second": grid.GetNumberOfCells() / median}
            if rname.startswith("ours"):
                m = sc.mapper
                w, h = sc.window.GetSize()
                row["pieces"] = int(m.GetNumberOfPiecesRendered())
                row["gpu_bytes"] = int(m.GetGPUMemoryBytes())
                # what grows with the mesh: less the float image (16 B/pixel) and the Psi table
                row["gpu_bytes_per_tet"] = (row["gpu_bytes"] - 16 * w * h - (4 * 512 * 512 if m.GetIntegrationMode() == 1 else 0)) / row["tets"]
                row["cpu_bytes_per_tet"] = m.GetCPUMemoryBytes() / row["tets"]
                row["profile_s"] = frame_profile(sc)
            # the same frame with the mesh a few pixels wide: what every cell costs before fragments
            sc.default_view(dolly=0.02)
            row["tiny_view_frame_s"] = sc.render_timed(3)[1]
            out["tets"].append(row)
            print("   scaling %8d tets %-30s median %.3f s (%.2e tets/s), tiny view %.3f s %s" % (
                row["tets"], rname, median, row["tets_per_second"], row["tiny_view_frame_s"],
                row.get("profile_s", "")), flush=True)
        use_mapper(sc, ours(0)(), grid)
        del sc
    grid = S.wavelet(26)
    prop.SetScalarOpacityUnitDistance(20.0 / 25)
    sc = S.Scene(grid, prop, ours(1)(), size=(256, 256))
    sc.volume.SetScale(20.0 / 25)
    for side in ([128, 256] if quick else [256, 512, 1024]):
        sc.window.SetSize(side, side)
        for rname, make in [("ours partial pre-integration", ours(1)), ("ours average", ours(0)),
                            ("VTK projected tetrahedra", vtk_pt)]:
            use_mapper(sc, make(), grid)
            sc.default_view()
            first, median = sc.render_timed(frames)
            row = {"renderer": rname, "size": [side, side], "tets": grid.GetNumberOfCells(), "median_frame_s": median}
            if rname.startswith("ours"):
                row["profile_s"] = frame_profile(sc)
            out["image"].append(row)
            print("   scaling %4d^2 %-30s median %.3f s %s" % (side, rname, median, row.get("profile_s", "")),
                  flush=True)
    return out


ISOSURFACE_BLEND = 5  # vtkVolumeMapper::ISOSURFACE_BLEND


def isosurface_scene(data, frames, outdir, size=512):
    """An isosurface through Blunt Fin's flow (density 1.2, opacity 0.5, the
    bluntfin scene's transfer function and view), unlit: ours with the surface
    in the volume, lit, and alone (ISOSURFACE_BLEND), against the exact
    reference drawing the same; and the usual way, contour polygons
    (vtkContourFilter, translucent, coloured by the colour map) with VTK's
    projected tetrahedra or with ours for the volume, which VTK composites one
    after the other (the translucent polygons first, the volume over them), so
    the surface shows wholly behind the volume. Writes
    OUT/isosurface_bluntfin.png: exact | ours | ours, lit | contour + VTK PT |
    |contour + VTK PT - exact| x 4."""
    value, opacity = 1.2, 0.5
    grid = plot3d(data, "bluntfinxyz.bin", "bluntfinq.bin")
    prop = tf_property(COOL_WARM(0.19, 4.98), [(0.2, 0), (0.87, 0.01), (1.3, 0.15), (2.6, 0.6), (5.0, 1.0)], 0.61)
    S.set_isosurfaces(prop, [value])
    w = h = size
    print("\n== isosurface in the volume: bluntfin, density %g, opacity %g: %d tetrahedra, %dx%d" % (
        value, opacity, grid.GetNumberOfCells(), w, h), flush=True)
    sc = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(w, h))
    sc.default_view(40, 25, 1.2)
    view_camera = vtk.vtkCamera()
    view_camera.DeepCopy(sc.camera)

    def exact(lit=False, blend=0):
        ref = S.vtkPartialPreIntegrationReference()
        ref.IsosurfacesInVolumeOn()
        ref.SetIsosurfaceOpacity(opacity)
        ref.SetBlendMode(blend)
        prop.SetShade(lit)
        out = vtk.vtkFloatArray()
        t = time.perf_counter()
        ref.Render(grid, prop, view_camera, w, h, out)  # lit: a headlight, as the renderer's
        seconds = time.perf_counter() - t
        prop.ShadeOff()
        return S.vtk_to_numpy(out).reshape(h, w, 4).copy(), seconds

    exact_img, exact_s = exact()
    exact_lit, _ = exact(lit=True)
    exact_alone, _ = exact(blend=ISOSURFACE_BLEND)
    print("   exact reference: %.2f s" % exact_s, flush=True)
    contour = S.contour_actor(grid, [value], prop, opacity)
    t = time.perf_counter()
    contour.GetMapper().Update()
    contour_s = time.perf_counter() - t
    triangles = contour.GetMapper().GetInput().GetNumberOfCells()
    print("   vtkContourFilter: %.3f s, %d triangles" % (contour_s, triangles), flush=True)

    def ours(surfaces=True, lit=False, blend=0):
        def make():
            m = S.vtkPartialPreIntegrationMapper()
            m.SetIsosurfacesInVolume(surfaces and blend == 0)
            m.SetIsosurfaceOpacity(opacity)
            m.SetBlendMode(blend)
            return m
        return make
    cases = [("ours, volume alone (no surface)", ours(False), None, False, False),
             ("ours, surface in the volume", ours(), exact_img, False, False),
             ("ours, surface in the volume, lit (headlight)", ours(lit=True), exact_lit, True, False),
             ("ours, surface alone (ISOSURFACE_BLEND)", ours(blend=ISOSURFACE_BLEND), exact_alone, False, False),
             ("contour polygons + VTK projected tetrahedra", vtk_pt, exact_img, False, True),
             ("contour polygons + ours (volume alone)", ours(False), exact_img, False, True)]
    rows, images = [], {"exact": exact_img[..., :3]}
    for rname, make, reference, lit, polygons in cases:
        use_mapper(sc, make(), grid)
        prop.SetShade(lit)
        if polygons:
            sc.renderer.AddActor(contour)
        sc.camera.DeepCopy(view_camera)
        first, median = sc.render_timed(frames)
        sc.camera.DeepCopy(view_camera)
        sc.window.Render()
        rgb, _ = sc.rgb()
        row = {"renderer": rname, "first_frame_s": first, "median_frame_s": median, "frames": frames}
        if reference is not None:
            row["error_8bit_rgb"] = S.errors(S.window_rgba(rgb), reference[..., :3])
        if rname.startswith("ours") and not polygons:
            m = sc.mapper
            if reference is not None:
                row["error_float_rgba"] = S.float_errors(sc.float_image(), reference, grid, view_camera,
                                                         values=[value])
            row["pieces"] = int(m.GetNumberOfPiecesRendered())
            row["cells"] = int(m.GetNumberOfCellsRendered())
            row["isosurfaces"] = int(m.GetLastRenderIsosurfaces())
        if polygons:
            sc.renderer.RemoveActor(contour)
        prop.ShadeOff()
        rows.append(row)
        images[rname] = rgb.astype(np.float64) / 255.0
        e, f = row.get("error_8bit_rgb"), row.get("error_float_rgba")
        print("   %-46s first %7.3f s  median %7.3f s%s%s" % (
            rname, first, median,
            "  max %.4f  rms %.5f  >1/255 %5.1f%%" % (e["max"], e["rms"], 100 * e["over_1_255"]) if e else "",
            "  float max %.2e (%d ties, %d at the surface's edges on faces)" % (
                f["max"], f["ties"], f["surface_ties"]) if f else ""),
            flush=True)
    use_mapper(sc, ours(False)(), grid)
    vtk_way = images["contour polygons + VTK projected tetrahedra"]
    strip = np.concatenate([images["exact"], images["ours, surface in the volume"],
                            images["ours, surface in the volume, lit (headlight)"], vtk_way,
                            np.clip(4 * np.abs(vtk_way - images["exact"]), 0, 1)], axis=1)
    S.write_png(strip, os.path.join(outdir, "isosurface_bluntfin.png"))
    return {"name": "bluntfin_isosurface", "tets": grid.GetNumberOfCells(), "size": [w, h],
            "value": value, "opacity": opacity, "exact_seconds": exact_s, "contour_seconds": contour_s,
            "contour_triangles": triangles, "renderers": rows}


def quick_facts(results, checks):
    """Checks the facts that must always hold (never a timing) with checks.check()."""
    for scene in results["scenes"]:
        by = {r["renderer"]: r for r in scene["renderers"]}
        ppi = by["ours partial pre-integration"]["error_float_rgba"]["max"]
        avg = by["ours average"]["error_float_rgba"]["max"]
        if scene.get("extreme"):
            checks.check(ppi < avg, "%s: partial pre-integration error %.3g below Average's %.3g" % (scene["name"], ppi, avg))
        for r in scene["renderers"]:
            t = r["options"].get("table", 512 if r["options"].get("mode") == "partial" else None)
            if r["renderer"].startswith("ours") and r["options"].get("mode") == "partial" and t and t >= 512 \
                    and r["options"].get("split", True) and r["options"].get("sort") is None \
                    and r["options"].get("sample_distance", 1) == 1:
                checks.check(r["error_float_rgba"]["max"] <= 1 / 1024.0,
                             "%s: %s float error %.2e <= 1/1024" % (scene["name"], r["renderer"], r["error_float_rgba"]["max"]))


def run_scene(scene, renderers, args):
    name, build, make_prop, view, size, extreme, only = scene
    grid, prop = build(), make_prop()
    if only is not None:
        renderers = [r for r in renderers if r[0] in only]
    res = measure_scene(name, grid, prop, view, size, renderers, args.frames, args.out)
    res["extreme"] = extreme
    return res


def rerun_scenes(args):
    """--scenes: the named scenes alone into OUT/results.json (a new one if
    there is none), each dated, replacing the scene of its name."""
    wanted = [n for n in args.scenes.split(",") if n]
    available = scenes(args.data, args.quick)
    unknown = [n for n in wanted if n not in [sc[0] for sc in available]]
    if unknown:
        print("no scene %s; the scenes: %s" % (", ".join(unknown), ", ".join(sc[0] for sc in available)))
        return 1
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "results.json")
    if os.path.exists(path):
        with open(path) as f:
            results = json.load(f)
    else:
        results = new_results(args)
    renderers = renderer_list(args.quick)
    for scene in available:
        if scene[0] not in wanted:
            continue
        res = run_scene(scene, renderers, args)
        res["date"] = time.strftime("%Y-%m-%d %H:%M")
        res["frames"] = args.frames
        res["load_average"] = os.getloadavg()[1]  # over the run's last 5 minutes
        names = [sc["name"] for sc in results["scenes"]]
        if res["name"] in names:
            results["scenes"][names.index(res["name"])] = res
        else:
            results["scenes"].append(res)
    with open(path, "w") as f:
        json.dump(results, f, indent=1)
    replot(args.out)
    print("\nwrote %s/results.json (scenes %s), results.md, trade.png" % (args.out, ", ".join(wanted)))
    return 0


def new_results(args):
    return {"date": time.strftime("%Y-%m-%d %H:%M"), "frames": args.frames, "quick": args.quick,
            "machine": {"cpu": "%s, %d cores" % (platform.processor() or platform.machine(), os.cpu_count()),
                        "gl_renderer": gl_renderer_string(), "vtk": vtk.vtkVersion.GetVTKVersion()},
            "scenes": []}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="build/bench")
    ap.add_argument("--data", default=DEFAULT_DATA)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--no-scaling", action="store_true")
    ap.add_argument("--replot", action="store_true", help="only rewrite results.md and trade.png")
    ap.add_argument("--scaling-only", action="store_true",
                    help="rerun only the scaling series into an existing results.json")
    ap.add_argument("--colormap-only", action="store_true",
                    help="rerun only the colour-map series into results.json (a new one if there "
                         "is none)")
    ap.add_argument("--scenes", metavar="NAME,...",
                    help="only these scenes (of the --quick set with --quick), into OUT/results.json: "
                         "each replaces the scene of its name (or is added), dated; then results.md "
                         "and trade.png are rewritten")
    ap.add_argument("--isosurface-only", action="store_true",
                    help="only the isosurface scene: OUT/isosurface.json, isosurface.md, isosurface_bluntfin.png")
    args = ap.parse_args()
    if args.replot:
        replot(args.out)
        return 0
    if args.isosurface_only:
        os.makedirs(args.out, exist_ok=True)
        results = {"date": time.strftime("%Y-%m-%d %H:%M"), "frames": args.frames,
                   "machine": {"cpu": "%s, %d cores" % (platform.processor() or platform.machine(), os.cpu_count()),
                               "gl_renderer": gl_renderer_string(), "vtk": vtk.vtkVersion.GetVTKVersion()}}
        results["isosurface"] = isosurface_scene(args.data, args.frames, args.out)
        results["isosurface"]["load_average"] = os.getloadavg()[1]  # over the run's last 5 minutes
        with open(os.path.join(args.out, "isosurface.json"), "w") as f:
            json.dump(results, f, indent=1)
        with open(os.path.join(args.out, "isosurface.md"), "w") as f:
            f.write("# Benchmark: an isosurface in the volume\n\n" + isosurface_markdown(results))
        print("\nwrote %s/isosurface.json, isosurface.md, isosurface_bluntfin.png" % args.out)
        return 0
    if args.colormap_only or args.scaling_only:
        # rerun series into an existing results.json
        path = os.path.join(args.out, "results.json")
        if os.path.exists(path):
            with open(path) as f:
                results = json.load(f)
        elif args.scaling_only:
            print("no %s to rerun the scaling series into (make bench first)" % path)
            return 1
        else:
            # the colour-map series alone: a results.json of its own
            os.makedirs(args.out, exist_ok=True)
            results = new_results(args)
        if args.scaling_only:
            results["scaling"] = scaling(args.frames, False)
            results["scaling_date"] = time.strftime("%Y-%m-%d %H:%M")
        results["colormap"] = colormap_series(args.frames, False)
        results["colormap_date"] = time.strftime("%Y-%m-%d %H:%M")
        with open(path, "w") as f:
            json.dump(results, f, indent=1)
        replot(args.out)
        return 0
    if args.scenes:
        return rerun_scenes(args)
    os.makedirs(args.out, exist_ok=True)
    results = new_results(args)
    renderers = renderer_list(args.quick)
    for scene in scenes(args.data, args.quick):
        results["scenes"].append(run_scene(scene, renderers, args))
    if not args.quick and os.path.isdir(args.data):
        results["isosurface"] = isosurface_scene(args.data, args.frames, args.out)
        results["isosurface"]["load_average"] = os.getloadavg()[1]
    if not args.no_scaling:
        results["scaling"] = scaling(args.frames, args.quick)
        results["colormap"] = colormap_series(args.frames, args.quick)
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write(markdown(results))
    trade_plot(results, os.path.join(args.out, "trade.png"))
    print("\nwrote %s/results.json, results.md, trade.png and one PNG per scene" % args.out)
    if args.quick:
        print("bench-quick facts:")
        checks = Checks()
        quick_facts(results, checks)
        return checks.finish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
