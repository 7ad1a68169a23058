"""A thin shell crushed and folded onto itself (ppi_scenes.folded_shell: a
slab two cells thick bent into a U or an S, a fifth of its thickness between
the arms, irregular cells), three views, the default visibility order against
the exact reference in float: every pixel both cover within 1/1024, and
pixels only one covers (ties, counted as TestFuzz counts them) at most 1% of
the covered pixels. Rays leave the mesh and enter it again; face adjacency alone does
not order their runs.

CASE U-inverted / S-inverted: the same with 2% of the interior nodes pushed
across the next layer, so that cells are inverted and overlap their
neighbours. The reference composites each cell's segment whole, in the order
of the segments' midpoints along the ray (the entry order wherever segments
are apart), which no one order of whole cells need match for every ray:
where cells overlap, the error must stay within the measured bound; where two
overlapping cells are entered at the same point (a cell folded over its
neighbour, entered through their shared face: entry ties) the order of whole
cells matches it on some rays only, and those pixels have a bound of their
own. Elsewhere every pixel within 1/1024; and, entry ties apart, the max and
the rms error must not exceed the cell-centre order's.

CASE can FILE: the same checks on a real deformed mesh, ../shared/data's
can.vtu (a crushed can, 339 of its 28800 tetrahedra inverted), as ParaView
first shows it (ppi_scenes.paraview_default_property) by its first scalar
and its first vector (Magnitude), three views; where cells overlap, entry
ties apart, within 1/1024 or the cell-centre order's error there.

With inverted cells the default mapper finds the cells that overlap and
composites the pixels they cover per pixel (PerPixelOverlaps): every pixel,
entry ties too, must be within 1/1024 and the lists must have been used,
none left out. With PerPixelOverlaps off (the order alone, what a context
without OpenGL 4.3 gets) the bounds the order alone met: where cells overlap,
entry ties apart, 1/1024 (the can: or the cell-centre order's error there).

Usage: TestFoldedShells.py U|S|U-inverted|S-inverted [SORT MODE]
       TestFoldedShells.py can FILE [SORT MODE]
(SORT MODE 0, 1, 2: centroid, power distance, topological; default: the mapper's)"""
import sys

import numpy as np

import ppi_scenes as S
from ppi_check import Checks

case = sys.argv[1]
args = sys.argv[2:]
BOUND = 1 / 1024.0
W = H = 240
checks = Checks()
check = checks.check
if case == "can":
    import vtk
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(args.pop(0))
    tets = vtk.vtkDataSetTriangleFilter()
    tets.SetInputConnection(reader.GetOutputPort())
    tets.TetrahedraOnlyOn()
    tets.Update()
    grid = vtk.vtkUnstructuredGrid()
    grid.DeepCopy(tets.GetOutput())
    pd = grid.GetPointData()
    # the first scalar array (ParaView colours by the first) and the first vector
    arrays = [next(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())
                   if pd.GetArray(i).GetNumberOfComponents() == n) for n in (1, 3)]
    inverted = True
    # the order alone (PerPixelOverlaps off: no OpenGL 4.3): away from overlapping cells
    # measured 1.05/1024 on one pixel (by GlobalNodeId, view (30, 20), where the order broke
    # 144 cycles of face links and boundary pairs near the folds), where they overlap within
    # 1/1024 or the cell-centre order's error there
    ORDER_APART_BOUND = 1.5 / 1024.0
    ORDER_OVERLAP_BOUND = None
    VIEWS = [(30, 20, 1.2), (120, -10, 1.3), (250, 60, 1.1)]
else:
    shape, inverted = case.split("-")[0], case.endswith("-inverted")
    # the order alone (PerPixelOverlaps off): where cells overlap, entry ties apart, measured
    # worst 0.911/1024 (S-inverted, view (25, 35))
    ORDER_APART_BOUND = BOUND
    ORDER_OVERLAP_BOUND = 1 / 1024.0
    VIEWS = [(0, 0, 1.3), (25, 35, 1.3), (80, 10, 1.2)]
    grid = S.folded_shell(shape, nu=90, nv=16, nw=2, inverted=0.02 if inverted else 0.0)
    arrays = [None]
volumes = S.signed_volumes(grid)
check(((volumes < 0).sum() > 0) == inverted,
      "%s: %d tetrahedra, %d inverted" % (case, grid.GetNumberOfCells(), min((volumes < 0).sum(), (volumes > 0).sum())))
mapper = S.vtkPartialPreIntegrationMapper()
if args:
    mapper.SetDepthSortMode(int(args[0]))
centroid = S.vtkPartialPreIntegrationMapper()
centroid.SetDepthSortModeToCentroid()
centroid.SetInputData(grid)
scenes = {}
for array, (azimuth, elevation, dolly) in [(a, v) for a in arrays for v in VIEWS]:
    if array not in scenes:
        if array:
            grid.GetPointData().SetActiveScalars(array)
            grid.Modified()
        prop = S.paraview_default_property(grid, array) if array else S.folded_property()
        scenes[array] = S.Scene(grid, prop, mapper, size=(W, H))
    sc = scenes[array]
    sc.volume.SetMapper(mapper)
    sc.default_view(azimuth, elevation, dolly)
    sc.window.Render()
    image = sc.float_image()
    exact = sc.exact()
    overlap = S.overlap_pixels(grid, sc.camera, W, H, entry_ties=True) if inverted else None
    e = S.float_errors(image, exact, grid, sc.camera, BOUND, overlap=overlap)
    view = "%sview (%g, %g): " % (array + ", " if array else "", azimuth, elevation)
    check(e["max"] <= BOUND and e["over"] == 0,
          view + "every pixel within 1/1024: max %.3g/1024, %d over 1/1024" % (1024 * e["max"], e["over"]))
    check(e["ties"] <= 0.01 * e["covered"], view + "pixels only one covers %d of %d covered" % (e["ties"], e["covered"]))
    print("   cycles broken: %d" % mapper.GetLastSortCycles())
    if inverted:
        check(mapper.GetLastRenderOverlappingCells() > 0 and mapper.GetLastRenderListFragments() > 0
              and mapper.GetLastRenderListOverflow() == 0,
              view + "per pixel where cells overlap: %d overlapping cells, %d fragments listed, %d left out" % (
                  mapper.GetLastRenderOverlappingCells(), mapper.GetLastRenderListFragments(),
                  mapper.GetLastRenderListOverflow()))
        tied = overlap[1] & (image[..., 3] > 0) & (exact[..., 3] > 0)
        sc.volume.SetMapper(centroid)
        sc.mapper = centroid
        sc.window.Render()
        other = sc.float_image()
        c = S.float_errors(other, exact, grid, sc.camera, BOUND, overlap=overlap)
        sc.mapper = mapper
        check(e["overlap_max"] <= BOUND,
              view + "where cells overlap (%d px), entry ties apart: max %.3g/1024" % (
                  e["overlap_pixels"], 1024 * e["overlap_max"]))
        worst = [float(np.abs(a - exact).max(axis=2)[tied].max(initial=0)) for a in (image, other)]
        check(worst[0] <= BOUND, view + "entry ties (%d px): max %.3g/1024 (the cell-centre order's %.3g/1024)" % (
            tied.sum(), 1024 * worst[0], 1024 * worst[1]))
        # the order alone
        sc.volume.SetMapper(mapper)
        mapper.PerPixelOverlapsOff()
        sc.window.Render()
        o = S.float_errors(sc.float_image(), exact, grid, sc.camera, BOUND, overlap=overlap)
        mapper.PerPixelOverlapsOn()
        bound = ORDER_OVERLAP_BOUND if ORDER_OVERLAP_BOUND is not None else max(BOUND, c["overlap_max"])
        check(o["max"] <= ORDER_APART_BOUND and o["overlap_max"] <= bound and mapper.GetLastRenderListFragments() == 0,
              view + "the order alone: away from overlaps max %.3g/1024 (bound %.3g/1024), where cells overlap, "
              "entry ties apart, %.3g/1024 (bound %.3g/1024)" % (
                  1024 * o["max"], 1024 * ORDER_APART_BOUND, 1024 * o["overlap_max"], 1024 * bound))
        rms = [float(np.sqrt(((a - exact)[~tied] ** 2).mean())) for a in (image, other)]
        check(max(e["max"], e["overlap_max"]) <= max(c["max"], c["overlap_max"]) and rms[0] <= rms[1],
              view + "entry ties apart: max %.3g/1024, rms %.3g/1024; the cell-centre order's %.3g/1024, %.3g/1024" % (
                  1024 * max(e["max"], e["overlap_max"]), 1024 * rms[0], 1024 * max(c["max"], c["overlap_max"]),
                  1024 * rms[1]))
sys.exit(checks.finish())
