"""A camera path that enters the mesh, crosses it and leaves it: the near
plane clips cells (VTK's projected tetrahedra mapper drops every cell crossing
it, measured for the record); every frame must be finite and within 1/255 of
the exact reference, whose rays also start at the near plane."""
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

W = H = 64
grid = S.random_mesh(n_points=500, seed=11)
prop = S.simple_property(((0.0, 0.05), (1.0, 0.6)), unit_distance=0.3)
sc = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(W, H))
pt = S.Scene(grid, prop, vtk.vtkOpenGLProjectedTetrahedraMapper(), size=(W, H))
checks = Checks()
# in along +x looking ahead, then out through the far side looking back
path = [(x, +1.0) for x in np.linspace(-1.5, 0.9, 6)] + [(x, -1.0) for x in (0.3, 1.2, 2.5)]
for step, (x, look) in enumerate(path):
    cam = sc.camera
    cam.SetPosition(x, 0.45, 0.55)
    cam.SetFocalPoint(x + look, 0.5, 0.5)
    cam.SetViewUp(0, 0, 1)
    cam.SetViewAngle(60)
    sc.renderer.ResetCameraClippingRange()
    inside = 0 < x < 1
    sc.window.Render()
    img = sc.float_image()
    exact = sc.exact()
    e = S.errors(img, exact)
    pt.camera.DeepCopy(cam)
    pt.window.Render()
    rgb, _ = pt.rgb()
    ept = S.errors(S.window_rgba(rgb), exact[..., :3])
    checks.check(e["max"] <= 1 / 255.0 and np.isfinite(img).all(),
                 "camera x=%5.2f %-8s near %.3g: ours max %.5f, VTK projected tetrahedra max %.4f, exact alpha max %.2f" % (
                     x, "inside" if inside else "outside", cam.GetClippingRange()[0], e["max"],
                     ept["max"], exact[..., 3].max()))
sys.exit(checks.finish())
