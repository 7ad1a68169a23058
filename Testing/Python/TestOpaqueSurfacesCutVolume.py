"""Opaque surfaces cut the ray segments at their depth. An opaque plane and an
opaque sphere inside a volume, parallel and perspective projection: the
mapper reads the opaque depth (GetLastRenderOpaqueDepth), its float image is
within 1/255 of the exact reference stopped at the same depth, the final
picture is within 2/255 of exact-volume-over-surfaces, and the volume uncut
would be more than 10 times further off (so the scene tests the cut). VTK's
projected tetrahedra mapper (whole-fragment depth test) is measured for the
record. Writes TEMPDIR/TestOpaqueSurfacesCutVolume_<case>.png (exact over the surfaces | ours | VTK's).
Usage: TestOpaqueSurfacesCutVolume.py TEMPDIR"""
import os
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

temp = sys.argv[1] if len(sys.argv) > 1 else "."
W = H = 128
checks = Checks()
grid = S.random_mesh(n_points=600, seed=3)
prop = S.simple_property(((0.0, 0.2), (1.0, 0.9)), unit_distance=0.15)


def surface(kind):
    if kind == "plane":
        src = vtk.vtkPlaneSource()
        src.SetOrigin(-0.2, -0.2, 0.45)
        src.SetPoint1(1.2, -0.2, 0.55)
        src.SetPoint2(-0.2, 1.2, 0.45)
        src.SetResolution(4, 4)
    else:
        src = S.sphere_source((0.5, 0.5, 0.5), 0.28)
    return S.surface_actor(src)


for kind in ("plane", "sphere"):
    for parallel in (False, True):
        name = "%s_%s" % (kind, "parallel" if parallel else "perspective")
        sc = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(W, H))
        actor = surface(kind)
        sc.renderer.AddActor(actor)
        sc.camera.SetParallelProjection(parallel)
        sc.default_view(azimuth=25, elevation=35, dolly=1.2)
        # the surfaces alone: their colour and depth
        sc.volume.VisibilityOff()
        sc.window.Render()
        surf_rgb, _ = sc.rgb()
        depth = vtk.vtkFloatArray()
        sc.window.GetZbufferData(0, 0, W - 1, H - 1, depth)
        sc.volume.VisibilityOn()
        sc.window.Render()
        used = sc.mapper.GetLastRenderOpaqueDepth()
        ours = sc.float_image()
        final, _ = sc.rgb()
        ref = S.vtkPartialPreIntegrationReference()
        ref.SetOpaqueDepth(depth)
        out = vtk.vtkFloatArray()
        ref.Render(grid, prop, sc.camera, W, H, out)
        exact = S.vtk_to_numpy(out).reshape(H, W, 4).copy()
        e = S.errors(ours, exact)
        composite = exact[..., :3] + (1 - exact[..., 3:4]) * surf_rgb / 255.0
        ef = S.errors(final / 255.0, composite)
        # VTK's mapper on the same scene
        pt = S.Scene(grid, prop, vtk.vtkOpenGLProjectedTetrahedraMapper(), size=(W, H))
        pt.renderer.AddActor(surface(kind))
        pt.camera.DeepCopy(sc.camera)
        pt.window.Render()
        pt_rgb, _ = pt.rgb()
        ept = S.errors(pt_rgb / 255.0, composite)
        # without cutting, how much would be wrong?
        sc.renderer.RemoveActor(actor)
        sc.window.Render()
        uncut = S.errors(sc.float_image(), exact)
        checks.check(used and e["max"] <= 1 / 255.0 and ef["max"] <= 2 / 255.0 and uncut["max"] > 10 * e["max"],
                     "%-22s volume max %.5f, picture max %.4f (VTK PT %.4f), uncut volume would err %.4f" % (
                         name, e["max"], ef["max"], ept["max"], uncut["max"]))
        S.write_png(np.concatenate([composite, final / 255.0, pt_rgb / 255.0], axis=1),
                    os.path.join(temp, "TestOpaqueSurfacesCutVolume_%s.png" % name))
sys.exit(checks.finish())
