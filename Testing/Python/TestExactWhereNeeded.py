"""Issue 5: splitting at transfer-function nodes, Exact mode, both attenuation
conventions, constant attenuation, cell data, and only the work a scene needs.
Each check compares the mapper's float image with the exact CPU reference."""
import sys

import numpy as np
import vtk

import ppi_scenes as S

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def finite(img):
    return bool(np.isfinite(img).all())


grid = S.random_mesh()
print("random Delaunay mesh: %d tetrahedra" % grid.GetNumberOfCells())
W = H = 96

# 1. narrow opacity peak inside cells
prop = S.peak_property()
m = S.vtkPartialPreIntegrationMapper()
sc = S.Scene(grid, prop, m, size=(W, H))
sc.default_view(dolly=1.1)
exact = sc.exact()
check(exact[..., 3].max() > 0.2, "the peak is visible in the exact image (max alpha %.2f)" % exact[..., 3].max())
res = {}
for name, mode, split in [("table+split", 1, True), ("exact+split", 2, True),
                          ("table, no split", 1, False), ("average", 0, False)]:
    m.SetIntegrationMode(mode)
    m.SetSplitAtTransferFunctionNodes(split)
    sc.window.Render()
    img = sc.float_image()
    res[name] = S.errors(img, exact)
    print("   narrow peak %-16s max %.5f rms %.6f split used: %s" % (
        name, res[name]["max"], res[name]["rms"], m.GetLastRenderSplit()))
check(res["table+split"]["max"] <= 1 / 255.0, "narrow peak with splitting within 1/255 of exact")
check(res["exact+split"]["max"] <= 1 / 255.0, "narrow peak, Exact mode with splitting within 1/255")
check(res["table, no split"]["max"] > 4 * res["table+split"]["max"],
      "without splitting the peak is far off (recorded above)")

# VTK's CPU partial pre-integration splits only at colour nodes
rc = vtk.vtkUnstructuredGridVolumeRayCastMapper()
rc.SetRayIntegrator(vtk.vtkUnstructuredGridPartialPreIntegration())
vsc = S.Scene(grid, prop, rc, size=(W, H))
vsc.camera.DeepCopy(sc.camera)
vsc.window.Render()
rgb, _ = vsc.rgb()
vtk_err = S.errors(S.window_rgba(rgb), exact[..., :3])
ours_rgb, _ = sc.rgb() if False else (None, None)
m.SetIntegrationMode(1)
m.SetSplitAtTransferFunctionNodes(True)
sc.window.Render()
ours_rgb, _ = sc.rgb()
ours_err = S.errors(S.window_rgba(ours_rgb), exact[..., :3])
print("   narrow peak, 8-bit images: VTK ray cast + vtkUnstructuredGridPartialPreIntegration max %.4f, ours %.4f"
      % (vtk_err["max"], ours_err["max"]))
check(vtk_err["max"] > 3 * ours_err["max"], "VTK's integrator (colour nodes only) misses the opacity peak; ours does not")

# 2. opacity 1 everywhere, both conventions: opaque, never NaN
for conv in (0, 1):
    prop1 = S.simple_property(((0.0, 1.0), (1.0, 1.0)), unit_distance=0.2)
    m1 = S.vtkPartialPreIntegrationMapper()
    m1.SetAttenuationConvention(conv)
    sc1 = S.Scene(grid, prop1, m1, size=(W, H))
    sc1.default_view(dolly=1.1)
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetAttenuationConvention(conv)
    out = vtk.vtkFloatArray()
    ref.Render(grid, prop1, sc1.camera, W, H, out)
    ex1 = S.vtk_to_numpy(out).reshape(H, W, 4)
    for mode in (1, 2):
        m1.SetIntegrationMode(mode)
        sc1.window.Render()
        img = sc1.float_image()
        e = S.errors(img, ex1)
        name = "opacity 1, %s convention, %s" % ("linear" if conv == 0 else "logarithmic", "table" if mode == 1 else "exact")
        check(finite(img) and e["max"] <= 1 / 255.0, "%s: finite, max error %.2g" % (name, e["max"]))
    if conv == 1:
        covered = ex1[..., 3] > 0
        check(bool((img[..., 3][covered] > 0.999).all()), "logarithmic convention: opacity 1 renders opaque")

# 3. constant attenuation: the closed form Psi(a,a), no table
prop2 = S.simple_property(((0.0, 0.3), (1.0, 0.3)))
m2 = S.vtkPartialPreIntegrationMapper()
sc2 = S.Scene(grid, prop2, m2, size=(W, H))
sc2.default_view(dolly=1.1)
ex2 = sc2.exact()
sc2.window.Render()
e = S.errors(sc2.float_image(), ex2)
check(m2.GetLastRenderConstantAttenuation() and e["max"] <= 1 / 255.0,
      "constant attenuation path used, max error %.2g" % e["max"])

# 4. cell data: homogeneous cells
cgrid = vtk.vtkUnstructuredGrid()
cgrid.DeepCopy(grid)
p2c = vtk.vtkPointDataToCellData()
p2c.SetInputData(grid)
p2c.Update()
cgrid = vtk.vtkUnstructuredGrid()
cgrid.DeepCopy(p2c.GetOutput())
prop3 = S.simple_property(((0.0, 0.1), (1.0, 0.8)), unit_distance=0.3)
m3 = S.vtkPartialPreIntegrationMapper()
sc3 = S.Scene(cgrid, prop3, m3, size=(W, H))
sc3.default_view(dolly=1.1)
ex3 = sc3.exact()
sc3.window.Render()
e = S.errors(sc3.float_image(), ex3)
check(m3.GetLastRenderCellScalars() and e["max"] <= 1 / 255.0, "cell-data path used, max error %.2g" % e["max"])

# 4b. a smooth colour map of 256 nodes: cells are split only where it bends
# (ppi::KeyNodes, 1/2048 in colour), so far fewer pieces, still within 1/255
prop5 = S.simple_property(((0.0, 0.2), (0.6, 0.8), (1.0, 0.3)), unit_distance=0.3)
cmap = prop5.GetRGBTransferFunction(0)
cmap.RemoveAllPoints()
for i in range(256):
    t = i / 255.0
    cmap.AddRGBPoint(t, 0.27 + 0.7 * t * t, 0.1 + 0.8 * np.sin(1.5 * t), 0.33 + 0.3 * np.cos(3 * t))
m5 = S.vtkPartialPreIntegrationMapper()
sc5 = S.Scene(grid, prop5, m5, size=(W, H))
sc5.default_view()
sc5.window.Render()
e = S.errors(sc5.float_image(), sc5.exact())
cells, pieces = m5.GetNumberOfCellsRendered(), m5.GetNumberOfPiecesRendered()
check(e["max"] <= 1 / 255.0 and pieces < 3 * cells,
      "256-node smooth colour map: max error %.2g, %d pieces for %d cells" % (e["max"], pieces, cells))

# 5. only the work a scene needs, nothing rebuilt that did not change
prop4 = S.simple_property(((-1.0, 0.1), (2.0, 0.6)))  # no node inside any cell's range
m4 = S.vtkPartialPreIntegrationMapper()
sc4 = S.Scene(grid, prop4, m4, size=(W, H))
sc4.default_view()
sc4.window.Render()
check(not m4.GetLastRenderSplit(), "no split loop when no node falls inside a cell")
counts = lambda: (m4.GetGeometryUploadCount(), m4.GetScalarUploadCount(),
                  m4.GetTransferFunctionUploadCount(), m4.GetPsiTableUploadCount(), m4.GetShaderBuildCount())
c0 = counts()
sc4.camera.Azimuth(10)
sc4.window.Render()
check(counts() == c0, "camera move: nothing uploaded or rebuilt %s" % (counts(),))
sorts = m4.GetSortCount()
image = sc4.float_image()
sc4.window.Render()
check(m4.GetSortCount() == sorts and np.array_equal(sc4.float_image(), image),
      "the same view again: no sort (order reused), the same image")
prop4.GetScalarOpacity().AddPoint(0.5, 0.9)
sc4.window.Render()
c1 = counts()
check(m4.GetSortCount() == sorts, "opacity edit: no sort")
sc4.camera.Azimuth(1e-3)
sc4.window.Render()
check(m4.GetSortCount() == sorts + 1, "camera nudged: sorted again")
check(c1[2] == c0[2] + 1 and c1[:2] == c0[:2] and m4.GetLastRenderSplit(),
      "opacity edit: only the transfer function re-uploaded, split now on %s" % (c1,))
arr = grid.GetPointData().GetScalars()
arr.SetValue(0, arr.GetValue(0) * 0.5)
arr.Modified()
sc4.window.Render()
c2 = counts()
check(c2[1] == c1[1] + 1 and c2[0] == c1[0], "scalar edit: scalars re-uploaded, geometry not %s" % (c2,))
m4.SetPsiTableSize(256)
sc4.window.Render()
m4.SetPsiTableSize(512)
sc4.window.Render()
check(m4.GetPsiTableUploadCount() == c2[3] + 2, "Psi table uploaded once per size change")

print("%d passed, %d failed" % (0, len(failures)) if failures else "all checks passed")
sys.exit(1 if failures else 0)
