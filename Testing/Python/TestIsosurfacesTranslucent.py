"""Two translucent isosurfaces inside a volume (a random Delaunay mesh): the
mapper draws both (GetLastRenderIsosurfaces), in depth order with the volume,
and its float image is within 1/1024 of the exact reference on every pixel
both cover that is no tie (ppi_scenes.float_errors: pixels only one covers,
and pixels within 1/128 pixel of a curve where a surface meets a cell face; at
most 1% ties), in perspective and parallel projection, from two sides; the surfaces change the image (by more
than 0.1). The usual way (vtkContourFilter polygons of the same
values, translucent, over vtkOpenGLProjectedTetrahedraMapper) is measured
against the same exact picture for the record. Writes
TEMPDIR/TestIsosurfacesTranslucent_<case>.png (exact | ours | VTK's).
Usage: TestIsosurfacesTranslucent.py [TEMPDIR]"""
import os
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

temp = sys.argv[1] if len(sys.argv) > 1 else "."
W = H = 160
VALUES = [0.45, 0.62]
OPACITY = 0.4
checks = Checks()
grid = S.random_mesh(n_points=800, seed=5)
prop = S.simple_property(((0.0, 0.1), (1.0, 0.5)), unit_distance=0.3)
S.set_isosurfaces(prop, VALUES)
reference = S.vtkPartialPreIntegrationReference()
reference.IsosurfacesInVolumeOn()
reference.SetIsosurfaceOpacity(OPACITY)

for parallel in (False, True):
    for azimuth in (30, 210):
        name = "%s_%d" % ("parallel" if parallel else "perspective", azimuth)
        mapper = S.vtkPartialPreIntegrationMapper()
        mapper.IsosurfacesInVolumeOn()
        mapper.SetIsosurfaceOpacity(OPACITY)
        sc = S.Scene(grid, prop, mapper, size=(W, H))
        sc.camera.SetParallelProjection(parallel)
        sc.default_view(azimuth=azimuth, elevation=20, dolly=1.2)
        sc.window.Render()
        ours = sc.float_image()
        rgb, _ = sc.rgb()
        drawn = mapper.GetLastRenderIsosurfaces()
        out = vtk.vtkFloatArray()
        reference.Render(grid, prop, sc.camera, W, H, out)
        exact = S.vtk_to_numpy(out).reshape(H, W, 4).copy()
        e = S.float_errors(ours, exact, grid, sc.camera, values=VALUES)
        mapper.IsosurfacesInVolumeOff()
        sc.window.Render()
        effect = float(np.abs(sc.float_image() - ours).max())
        # the usual way: contour polygons, translucent, and VTK's projected tetrahedra
        pt = S.Scene(grid, prop, vtk.vtkOpenGLProjectedTetrahedraMapper(), size=(W, H))
        pt.renderer.AddActor(S.contour_actor(grid, VALUES, prop, OPACITY))
        pt.camera.DeepCopy(sc.camera)
        pt.renderer.ResetCameraClippingRange()
        pt.window.Render()
        pt_rgb, _ = pt.rgb()
        ept = S.errors(pt_rgb / 255.0, exact[..., :3])
        eours = S.errors(rgb / 255.0, exact[..., :3])
        checks.check(drawn == 2 and e["max"] <= 1 / 1024.0 and e["ties"] <= max(2, 0.01 * e["covered"])
                     and effect > 0.1,
                     "%-16s %d surfaces, float max %.2e (%d ties of %d px), surfaces change the image "
                     "by %.3f; 8-bit picture max %.4f (contour polygons + VTK PT: %.4f)" % (
                         name, drawn, e["max"], e["ties"], e["covered"], effect, eours["max"], ept["max"]))
        S.write_png(np.concatenate([exact[..., :3], rgb / 255.0, pt_rgb / 255.0], axis=1),
                    os.path.join(temp, "TestIsosurfacesTranslucent_%s.png" % name))
sys.exit(checks.finish())
