"""Random scenes: COUNT random small meshes with random transfer functions,
cameras (some inside the mesh, some parallel), integration modes and
attenuation conventions, one check per scene. Two cases in three are Delaunay
meshes; one in six is a Delaunay mesh with a random 30% of its cells removed
(holes, pockets, pieces: rays leave it and re-enter), one in six a small
folded thin shell (ppi_scenes.folded_shell, U or S; half of them with 20% of
their interior nodes pushed through the next layer: inverted, overlapping
cells, which the mapper composites per pixel). Each render must report
no error (the mapper reports any OpenGL error), give no NaN/Inf pixel, and
agree with the exact reference in float within 1/1024 on every pixel both
cover. Pixels only one covers are ties (a ray that grazes a cell within float
precision), counted: at most 1% of the covered pixels, 2 at least. Which rays
meet a cell is the fragment shader's exact test, not the rasteriser's (each
footprint is drawn slightly enlarged), so no pixel near a footprint edge is
excused, but for cells with a corner behind the eye (the camera inside the
mesh), which are drawn unenlarged: a pixel over the bound within 1/128 pixel of
such a cell's projected edge is a tie too (ppi_scenes.eye_plane_edge_distance).
Usage: TestFuzz.py [COUNT] [SEED] [CASE] [SORT MODE, default 2 = topological, - for it] [loop]
(loop: cut cells never split into pieces, the fragment shader's loop over the
nodes instead)
(CASE: rerun that case alone and print its worst pixels and each sort mode's error)"""
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

count = int(sys.argv[1]) if len(sys.argv) > 1 else 200
seed = int(sys.argv[2]) if len(sys.argv) > 2 else 2026
only = int(sys.argv[3]) if len(sys.argv) > 3 and sys.argv[3] != "all" else None  # rerun one case
W = H = 40
BOUND = 1 / 1024.0  # float, every pixel both cover


def folded(like, seed):
    """A small folded shell, U or S, about as large as `like`."""
    rng = np.random.default_rng([seed, 2])
    shape = str(rng.choice(["U", "S"]))
    bends = 1 if shape == "U" else 2
    grid = S.folded_shell(shape, nu=int(rng.integers(12, 24)) * bends, nv=int(rng.integers(2, 6)),
                          nw=int(rng.integers(1, 3)), gap=float(rng.uniform(0.005, 0.05)),
                          width=float(rng.uniform(0.2, 1.0)), arm=float(rng.uniform(0.3, 1.0)),
                          seed=int(rng.integers(1 << 30)),
                          inverted=float(rng.choice([0.0, 0.2])))  # half with inverted cells
    b = like.GetBounds()
    points = S.vtk_to_numpy(grid.GetPoints().GetData())
    points *= (b[1] - b[0]) / max(np.ptp(points, axis=0).max(), 1e-30)
    grid.GetPoints().Modified()
    return grid


errors = []
mapper = S.vtkPartialPreIntegrationMapper()
mapper.SetDepthSortMode(int(sys.argv[4]) if len(sys.argv) > 4 and sys.argv[4] != "-" else 2)
if len(sys.argv) > 5 and sys.argv[5] == "loop":
    mapper.SetMaximumPiecesPerCell(0)  # cut cells not split: the fragment loop over the nodes
mapper.AddObserver(vtk.vtkCommand.ErrorEvent, lambda *a: errors.append(1))
window = vtk.vtkRenderWindow()
window.SetSize(W, H)
window.SetMultiSamples(0)
window.OffScreenRenderingOn()
renderer = vtk.vtkRenderer()
window.AddRenderer(renderer)
volume = vtk.vtkVolume()
volume.SetMapper(mapper)
renderer.AddVolume(volume)
reference = S.vtkPartialPreIntegrationReference()
checks = Checks()
worst = 0.0
total_ties = 0
for k in range(count) if only is None else [only]:
    rng = np.random.default_rng(seed * 1000 + k)
    grid = S.random_mesh(n_points=int(rng.integers(6, 40)), seed=int(rng.integers(1 << 30)),
                         scale=float(10 ** rng.uniform(-2, 2)))
    kind = ("delaunay", "delaunay", "delaunay", "delaunay", "holes", "folded")[k % 6]
    if kind != "delaunay":  # drawn apart: the Delaunay cases stay those of earlier runs
        grid = S.without_cells(grid, 0.3, [seed * 1000 + k, 1]) if kind == "holes" else folded(grid, seed * 1000 + k)
    prop = vtk.vtkVolumeProperty()
    color = vtk.vtkColorTransferFunction()
    opacity = vtk.vtkPiecewiseFunction()
    for x in np.sort(rng.uniform(0, 1, int(rng.integers(1, 6)))):
        color.AddRGBPoint(x, *rng.uniform(0, 1, 3))
    for x in np.sort(rng.uniform(0, 1, int(rng.integers(1, 6)))):
        opacity.AddPoint(x, float(rng.choice([rng.uniform(0, 1), 1.0, 0.0])))
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    bounds = grid.GetBounds()
    size = bounds[1] - bounds[0]
    prop.SetScalarOpacityUnitDistance(float(size * 10 ** rng.uniform(-1.5, 1)))
    mode, conv = int(rng.choice([1, 2])), int(rng.integers(0, 2))
    mapper.SetIntegrationMode(mode)
    mapper.SetAttenuationConvention(conv)
    reference.SetAttenuationConvention(conv)
    mapper.SetInputData(grid)
    volume.SetProperty(prop)
    cam = renderer.GetActiveCamera()
    cam.SetParallelProjection(bool(rng.random() < 0.3))
    cam.SetPosition(0, 0, 1)
    cam.SetFocalPoint(0, 0, 0)
    cam.SetViewUp(0, 1, 0)
    renderer.ResetCamera()
    cam.Azimuth(float(rng.uniform(0, 360)))
    cam.Elevation(float(rng.uniform(-80, 80)))
    cam.OrthogonalizeViewUp()
    inside = not cam.GetParallelProjection() and rng.random() < 0.25
    if inside:
        cam.SetPosition(*[0.5 * (bounds[2 * i] + bounds[2 * i + 1]) + 0.1 * size * rng.uniform(-1, 1) for i in range(3)])
    else:
        cam.Dolly(float(rng.uniform(0.7, 2.0)))
    renderer.ResetCameraClippingRange()
    before = len(errors)
    window.Render()
    arr = vtk.vtkFloatArray()
    ok_img = mapper.GetLastImage(window, arr)
    img = S.vtk_to_numpy(arr).reshape(H, W, 4) if ok_img else np.zeros((H, W, 4))
    out = vtk.vtkFloatArray()
    reference.Render(grid, prop, cam, W, H, out)
    exact = S.vtk_to_numpy(out).reshape(H, W, 4).copy()
    finite = bool(np.isfinite(img).all())
    both = (img[..., 3] > 0) & (exact[..., 3] > 0)
    d = np.abs(img - exact).max(axis=2)
    ties = int(((img[..., 3] > 0) != (exact[..., 3] > 0)).sum())
    over = [tuple(p) for p in np.argwhere(both & (d > BOUND))]
    if over and finite and not cam.GetParallelProjection():
        # cells with a corner behind the eye keep the rasteriser's coverage
        for p, dist in zip(over, S.eye_plane_edge_distance(grid, cam, W, H, over)):
            if dist < S.TIE_PIXELS:
                both[p] = False
                ties += 1
    err = float(d[both].max(initial=0.0)) if finite else float("inf")
    worst = max(worst, err)
    total_ties += ties
    bad = len(errors) > before or not finite or err > BOUND or ties > max(2, 0.01 * both.sum())
    if only is not None:
        print("  ties", ties, "pixels off by > bound:", int((both & (d > BOUND)).sum()), "covered", int((exact[..., 3] > 0).sum()), "gpu covered", int((img[..., 3] > 0).sum()))
        order = [divmod(int(idx), W) for idx in np.argsort(np.where(both, d, 0).ravel())[::-1][:6]]
        for (j, i), edge in zip(order, S.footprint_edge_distance(grid, cam, W, H, order)):
            print("  pixel", j, i, "footprint edge %.2g px away" % edge, "gpu", img[j, i], "exact", exact[j, i])
        sort_mode = mapper.GetDepthSortMode()
        for other in (0, 1, 2):
            mapper.SetDepthSortMode(other)
            window.Render()
            mapper.GetLastImage(window, arr)
            print("  sort mode %d error %.4g" % (other, float(np.abs(S.vtk_to_numpy(arr).reshape(H, W, 4) - exact).max())))
        mapper.SetDepthSortMode(sort_mode)
    checks.check(not bad, "case %d: %s, %d tets, mode %d, convention %d, %s%s: error %.4g, ties %d, messages %d, finite %s" % (
        k, kind, grid.GetNumberOfCells(), mode, conv, "parallel" if cam.GetParallelProjection() else "perspective",
        ", camera inside" if inside else "", err, ties, len(errors) - before, finite))
print("%d random scenes: worst error %.3g (bound %.3g), %d ties in all" % (count, worst, BOUND, total_ties))
sys.exit(checks.finish())
