"""A narrow opacity peak that lies between the vertex values of the cells:
the transfer function bends inside the cells, so each segment must be
integrated between the function's nodes. Split into pieces, the table and the
Exact integration are within 1/255 of the exact CPU reference, and so is the
table without splitting (the fragment shader's loop over the nodes); AVERAGE
mode, which takes the function at the segment's ends only, is far off (which
shows the scene needs the nodes). VTK's CPU partial
pre-integration (vtkUnstructuredGridPartialPreIntegration, which splits at
colour nodes only) misses the peak that ours renders."""
import sys

import vtk

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
grid = S.random_mesh()
print("random Delaunay mesh: %d tetrahedra" % grid.GetNumberOfCells())
W = H = 96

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
check(res["table, no split"]["max"] <= 1 / 255.0,
      "narrow peak without splitting (the fragment loop over the nodes) within 1/255")
check(res["average"]["max"] > 4 * max(res["table+split"]["max"], 1 / 1024.0),
      "AVERAGE mode (the function at the segment's ends only) is far off (recorded above)")

# VTK's CPU partial pre-integration splits only at colour nodes
rc = vtk.vtkUnstructuredGridVolumeRayCastMapper()
rc.SetRayIntegrator(vtk.vtkUnstructuredGridPartialPreIntegration())
vsc = S.Scene(grid, prop, rc, size=(W, H))
vsc.camera.DeepCopy(sc.camera)
vsc.window.Render()
rgb, _ = vsc.rgb()
vtk_err = S.errors(S.window_rgba(rgb), exact[..., :3])
m.SetIntegrationMode(1)
m.SetSplitAtTransferFunctionNodes(True)
sc.window.Render()
ours_rgb, _ = sc.rgb()
ours_err = S.errors(S.window_rgba(ours_rgb), exact[..., :3])
print("   narrow peak, 8-bit images: VTK ray cast + vtkUnstructuredGridPartialPreIntegration max %.4f, ours %.4f"
      % (vtk_err["max"], ours_err["max"]))
check(vtk_err["max"] > 3 * ours_err["max"], "VTK's integrator (colour nodes only) misses the opacity peak; ours does not")
sys.exit(checks.finish())
