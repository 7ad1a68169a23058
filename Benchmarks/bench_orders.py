"""Visibility orders against the exact integral, per mesh and view: for each
sort mode (centroid, power distance, topological) our float image's max error
over the pixels both cover (ppi_scenes.float_errors; ties, pixels only one
covers, counted as TestFuzz counts them), its rms over the image, the pixels
over 1/1024, the cycles the order broke (GetLastSortCycles)
and the sort's time (the frame profile's sort phase, median); VTK's projected
tetrahedra in 8 bits (max over the pixels whose 3x3 neighbourhood the exact
image covers, rms). Meshes with inverted cells get a second row per order for
the pixels whose ray crosses overlapping cells (ppi_scenes.overlap_pixels),
which the first row leaves out: max there but at entry ties (two overlapping
cells entered at the same point, where no order of whole cells matches the
reference's per-ray order on every ray), rms there, pixels over 1/1024 there;
and a third for the entry ties: max, pixels over 1/1024. Meshes: the folded
shells (U, S, with and without inverted cells), the generated meshes
(random_mesh also with 30% and 70% of its cells removed at random) and the
real datasets (every one of ../shared/data: Blunt Fin, combustor, SPX,
disk_out_ref, tetraMesh.vtk, ironProt.vtk as VTK's TestProjectedTetrahedra
thresholds it, can.vtu by its two arrays).

    . build/env.sh
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" /usr/bin/python3 Benchmarks/bench_orders.py \
        [--size 256] [--only 'NAME;...'] [--data DIR] [--json OUT.json]
"""
import argparse
import json
import os
import sys

import numpy as np
import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "Testing", "Python"))
import bench as B  # noqa: E402
import ppi_scenes as S  # noqa: E402

ORDERS = [("centroid", 0), ("power", 1), ("topological", 2)]
FOLDED_VIEWS = [(0, 0, 1.3), (25, 35, 1.3), (80, 10, 1.2)]


def meshes(data):
    """name -> (grid builder, property builder, views (azimuth, elevation, dolly))"""
    folded = lambda shape, inv: (lambda: S.folded_shell(shape, nu=120, nv=24, nw=2, inverted=inv),
                                 lambda: S.folded_property(), FOLDED_VIEWS)
    out = [("U", ) + folded("U", 0.0), ("U inverted", ) + folded("U", 0.02),
           ("S", ) + folded("S", 0.0), ("S inverted", ) + folded("S", 0.02)]
    gen_prop = lambda: B.tf_property([(0, 0.1, 0.2, 0.9), (0.5, 0.9, 0.9, 0.3), (1, 0.9, 0.1, 0.1)],
                                     [(0, 0.1), (1, 0.9)], 0.05)
    out.append(("random_mesh", lambda: S.random_mesh(n_points=2000, seed=7), gen_prop,
                [(30, 20, 1.1), (120, -30, 1.1), (250, 60, 1.1)]))
    out.append(("nonconvex_mesh", lambda: S.nonconvex_mesh(n_points=2000, seed=7), gen_prop,
                [(60, 15, 1.1), (0, 0, 1.1), (150, 40, 1.1)]))
    for fraction in (0.3, 0.7):
        out.append(("random_mesh, %d%% of cells removed" % (100 * fraction),
                    lambda f=fraction: S.without_cells(S.random_mesh(n_points=2000, seed=7), f), gen_prop,
                    [(30, 20, 1.1), (120, -30, 1.1), (250, 60, 1.1)]))
    if not os.path.isdir(data):
        print("no data directory %s: real datasets skipped" % data)
        return out
    real = {name: (build, prop, view) for name, build, prop, view, *_ in B.scenes(data, False)
            if name in ("bluntfin", "combustor", "spx", "disk_out_ref")}
    for name, (build, prop, (az, el, dolly)) in real.items():
        out.append((name, build, prop, [(az, el, dolly), (az + 110, el - 40, dolly), (az + 200, el + 35, dolly)]))
    # VTK's tiny test mesh as ParaView first shows it, and the thresholded iron
    # protein of VTK's TestProjectedTetrahedra with that test's transfer function
    import bench_paraview_defaults as D
    if os.path.exists(os.path.join(data, "tetraMesh.vtk")):
        out.append(("tetraMesh.vtk", lambda: D.vtu(data, "tetraMesh.vtk"),
                    lambda: S.paraview_default_property(D.vtu(data, "tetraMesh.vtk"), "scalars"), D.VIEWS))
    if os.path.exists(os.path.join(data, "ironProt.vtk")):
        out.append(("ironProt.vtk", lambda: iron_protein(data), iron_property,
                    [(20, 10, 1.5), (130, -30, 1.5), (220, 45, 1.5)]))
    # a crushed can (339 of 28800 cells inverted) as ParaView first shows it:
    # the first array and the first vector by Magnitude, Cool to Warm
    if os.path.exists(os.path.join(data, "can.vtu")):
        def can(array):
            grid = D.vtu(data, "can.vtu")
            grid.GetPointData().SetActiveScalars(array)
            return grid
        for array in ("GlobalNodeId", "DISPL"):
            out.append(("can.vtu, %s" % array, lambda a=array: can(a),
                        lambda a=array: S.paraview_default_property(can(a), a), D.VIEWS))
    return out


def iron_protein(data):
    """VTK's TestProjectedTetrahedra pipeline: the scalars above 80, tetrahedralized."""
    reader = vtk.vtkStructuredPointsReader()
    reader.SetFileName(os.path.join(data, "ironProt.vtk"))
    threshold = vtk.vtkThreshold()
    threshold.SetInputConnection(reader.GetOutputPort())
    threshold.SetUpperThreshold(80)  # THRESHOLD_UPPER keeps values >= the upper threshold
    threshold.SetThresholdFunction(vtk.vtkThreshold.THRESHOLD_UPPER)
    threshold.AllScalarsOff()
    tets = vtk.vtkDataSetTriangleFilter()
    tets.SetInputConnection(threshold.GetOutputPort())
    tets.Update()
    grid = vtk.vtkUnstructuredGrid()
    grid.DeepCopy(tets.GetOutput())
    return grid


def iron_property():
    """TestProjectedTetrahedra's: opacity (80, 0) (120, 0.2) (255, 0.2), colours 80 black,
    120 blue, 160 red, 200 green, 255 cyan, unit distance 1."""
    prop = vtk.vtkVolumeProperty()
    opacity = vtk.vtkPiecewiseFunction()
    for x, a in ((80, 0.0), (120, 0.2), (255, 0.2)):
        opacity.AddPoint(x, a)
    color = vtk.vtkColorTransferFunction()
    for x, r, g, b in ((80, 0, 0, 0), (120, 0, 0, 1), (160, 1, 0, 0), (200, 0, 1, 0), (255, 0, 1, 1)):
        color.AddRGBPoint(x, r, g, b)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(1.0)
    prop.SetInterpolationTypeToLinear()
    return prop


def interior(mask):
    """Pixels whose 3x3 neighbourhood lies in mask."""
    m = mask.copy()
    for dj in (-1, 0, 1):
        for di in (-1, 0, 1):
            m &= np.roll(np.roll(mask, dj, axis=0), di, axis=1)
    return m


def measure(name, grid, prop, views, size, inverted=False):
    rows = []
    ours = S.vtkPartialPreIntegrationMapper()
    sc = S.Scene(grid, prop, ours, size=(size, size))
    pt = vtk.vtkOpenGLProjectedTetrahedraMapper()
    pt.SetInputData(grid)
    for v, view in enumerate(views):
        sc.volume.SetMapper(ours)
        sc.default_view(*view)
        exact = sc.exact()
        overlap = S.overlap_pixels(grid, sc.camera, size, size, entry_ties=True) if inverted else None
        for oname, mode in ORDERS:
            ours.SetDepthSortMode(mode)
            sc.window.Render()
            cycles = int(ours.GetLastSortCycles())
            e = S.float_errors(sc.float_image(), exact, grid, sc.camera, overlap=overlap)
            ours.ProfileFramesOn()
            sorts = []
            view_camera = vtk.vtkCamera()
            view_camera.DeepCopy(sc.camera)
            for k in range(3):  # a new view each time: sorted again
                sc.camera.Azimuth(1e-4 if k % 2 == 0 else -1e-4)
                sc.window.Render()
                sorts.append(ours.GetLastFrameProfile()[1])
            ours.ProfileFramesOff()
            sc.camera.DeepCopy(view_camera)  # the next order sees the exact image's view
            rows.append({"mesh": name, "view": v, "order": oname, "float_max": e["max"], "rms": e["rms"],
                         "over": e["over"], "ties": e["ties"], "cycles": cycles, "sort_s": float(np.median(sorts)),
                         "overlap_max": e.get("overlap_max"), "overlap_rms": e.get("overlap_rms"),
                         "overlap_pixels": e.get("overlap_pixels"), "entry_ties": e.get("entry_ties"),
                         "entry_tie_max": e.get("entry_tie_max"), "overlap_over": e.get("overlap_over"),
                         "entry_tie_over": e.get("entry_tie_over")})
        sc.volume.SetMapper(pt)
        sc.window.Render()
        rgb, _ = sc.rgb()
        d = np.abs(S.window_rgba(rgb) - exact[..., :3]).max(axis=2)
        inner = interior(exact[..., 3] > 0)
        rows.append({"mesh": name, "view": v, "order": "VTK PT (8-bit)", "float_max": float(d[inner].max(initial=0)),
                     "rms": float(np.sqrt(((S.window_rgba(rgb) - exact[..., :3]) ** 2).mean())),
                     "over": None, "ties": None, "cycles": None, "sort_s": None, "overlap_max": None})
    sc.volume.SetMapper(ours)
    return rows


def table(rows):
    lines = ["| mesh | order | views: float max (x1024) | rms (x1024) | px over 1/1024 | cycles | sort (ms) |",
             "|---|---|---|---|---|---|---|"]
    keys = []
    for r in rows:
        if (r["mesh"], r["order"]) not in keys:
            keys.append((r["mesh"], r["order"]))
    for mesh, order in keys:
        rs = [r for r in rows if r["mesh"] == mesh and r["order"] == order]
        fmt = lambda k, f: " / ".join("-" if r[k] is None else f % r[k] for r in rs)
        scale = lambda k: " / ".join("%.2f" % (1024 * r[k]) for r in rs)
        sort = [1e3 * r["sort_s"] for r in rs if r["sort_s"] is not None]
        lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            mesh, order, scale("float_max"), scale("rms"), fmt("over", "%d"), fmt("cycles", "%d"),
            "%.1f" % np.median(sort) if sort else "-"))
        if rs[0].get("overlap_max") is not None:
            lines.append("| %s | %s, where cells overlap | %s | %s | %s (of %s px, %s entry ties) | | |" % (
                mesh, order, scale("overlap_max"), scale("overlap_rms"), fmt("overlap_over", "%d"),
                fmt("overlap_pixels", "%d"), fmt("entry_ties", "%d")))
            lines.append("| %s | %s, at entry ties | %s | | %s | | |" % (mesh, order, scale("entry_tie_max"),
                                                                    fmt("entry_tie_over", "%d")))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--only", default="", help="mesh names, separated by ';'")
    ap.add_argument("--data", default=B.DEFAULT_DATA)
    ap.add_argument("--json", default="")
    args = ap.parse_args()
    only = [s for s in args.only.split(";") if s]
    rows = []
    for name, build, make_prop, views in meshes(args.data):
        if only and name not in only:
            continue
        grid = build()
        volumes = S.signed_volumes(grid) if grid.GetCells().GetMaxCellSize() == 4 else np.zeros(1)
        inverted = int(min((volumes < 0).sum(), (volumes > 0).sum()))  # the orientation fewer cells have
        print("== %s: %d tetrahedra, %d inverted" % (name, grid.GetNumberOfCells(), inverted), flush=True)
        rows += measure(name, grid, make_prop(), views, args.size, inverted > 0)
        print(table([r for r in rows if r["mesh"] == name]), flush=True)
    print("\nAll (float errors x1024: 1 = 1/1024; VTK PT in 8 bits, x1024 too: 4 = 1/255)\n")
    print(table(rows))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
