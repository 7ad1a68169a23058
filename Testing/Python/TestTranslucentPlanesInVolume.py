"""Translucent geometry inside the volume, composited in depth order with it
(issue 17, item 2): unlit translucent planes cutting a random Delaunay mesh,
rendered with the renderer's depth peeling for volumes on (VTK's dual depth
peeling: the mapper draws, per peel, the parts of its segments in front of
and behind the peel's layers), against the exact reference with the same
planes as layers (vtkPartialPreIntegrationReference::AddTranslucentPlane:
each segment cut where a plane crosses it). The window's 8-bit RGB over
every pixel whose 3x3 neighbourhood the volume covers. One plane, two, and
one with an opaque sphere inside the volume (the reference stopped at the
window's depth, the sphere's flat colour behind), two views each; and the
same scenes with depth peeling off, where VTK draws the volume over the
translucent geometry: one warning, and an error far above the bound (so the
comparison can fail). Then more planes than peels (VTK alpha-blends the
layers left over, as for its ray caster): no OpenGL error, one warning
naming MaximumNumberOfPeels, the error reported.

Usage: TestTranslucentPlanesInVolume.py [DIRECTORY for the screenshots]"""
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

W = H = 200
# measured worst 2.45/255 (the opaque sphere; rms 0.6-0.8/255): the peels pass through
# VTK's 8-bit colour textures, once per layer
BOUND = 4 / 255.0
checks = Checks()
check = checks.check
grid = S.random_mesh(n_points=600, seed=3)
prop = S.simple_property(((0.0, 0.2), (1.0, 0.9)), unit_distance=0.15)

PLANES = {
    "one plane": [((0.0, 0.0, 1.0, -0.45), (0.1, 0.9, 0.2), 0.5)],
    "two planes": [((0.0, 0.0, 1.0, -0.3), (0.1, 0.9, 0.2), 0.4),
                   ((1.0, 0.2, 0.0, -0.6), (0.9, 0.8, 0.1), 0.6)],
    "one plane and an opaque sphere": [((0.0, 1.0, 0.0, -0.55), (0.2, 0.3, 0.9), 0.5)],
}
SPHERE = (0.8, 0.3, 0.3)  # the opaque sphere's flat colour


def sphere_actor():
    return S.surface_actor(S.sphere_source((0.45, 0.5, 0.5), 0.22), colour=SPHERE, lit=False)


def plane_actor(plane, colour, opacity):
    """A large quad on the plane (through the mesh's centre), unlit."""
    n = np.array(plane[:3]) / np.linalg.norm(plane[:3])
    centre = np.array([0.5, 0.5, 0.5])
    centre = centre - (np.dot(plane[:3], centre) + plane[3]) / np.dot(plane[:3], plane[:3]) * np.array(plane[:3])
    u = np.cross(n, [0.0, 1.0, 0.0] if abs(n[1]) < 0.9 else [1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    src = vtk.vtkPlaneSource()
    src.SetOrigin(*(centre - 5 * u - 5 * v))
    src.SetPoint1(*(centre + 5 * u - 5 * v))
    src.SetPoint2(*(centre - 5 * u + 5 * v))
    return S.surface_actor(src, colour, opacity, lit=False)


def exact(sc, planes, depth=None):
    out = vtk.vtkFloatArray()
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetOpaqueDepth(depth)
    for plane, colour, opacity in planes:
        ref.AddTranslucentPlane(*plane, *colour, opacity)
    check(ref.GetNumberOfTranslucentPlanes() == len(planes), "reference: %d planes" % len(planes))
    if not ref.Render(grid, prop, sc.camera, W, H, out):
        raise RuntimeError("reference failed")
    from vtk.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(out).reshape(H, W, 4).astype(np.float64)


def interior(alpha):
    """Pixels whose 3x3 neighbourhood the exact volume covers."""
    covered = alpha > 0
    inner = covered.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            inner &= np.roll(np.roll(covered, dy, axis=0), dx, axis=1)
    inner[0, :] = inner[-1, :] = inner[:, 0] = inner[:, -1] = False
    return inner


messages = []


@vtk.calldata_type(vtk.VTK_STRING)
def on_warning(obj, event, calldata):
    messages.append(calldata)


for name, planes in PLANES.items():
    for view in [(30, 20, 1.0), (200, -25, 1.1)]:
        for peeling in (True, False):
            mapper = S.vtkPartialPreIntegrationMapper()
            sc = S.Scene(grid, prop, mapper, size=(W, H))
            sc.default_view(*view)
            for plane, colour, opacity in planes:
                sc.renderer.AddActor(plane_actor(plane, colour, opacity))
            opaque = "opaque" in name
            if opaque:
                sc.renderer.AddActor(sphere_actor())
            sc.renderer.SetUseDepthPeeling(peeling)
            sc.renderer.SetUseDepthPeelingForVolumes(peeling)
            sc.renderer.SetMaximumNumberOfPeels(8)
            sc.renderer.SetOcclusionRatio(0.0)
            messages.clear()
            tag = mapper.AddObserver(vtk.vtkCommand.WarningEvent, on_warning)
            sc.window.Render()
            sc.window.Render()
            mapper.RemoveObserver(tag)
            rgb, _ = sc.rgb()
            depth = None
            if opaque:
                depth = vtk.vtkFloatArray()
                sc.window.GetZbufferData(0, 0, W - 1, H - 1, depth)
            if len(sys.argv) > 1:
                S.write_png(rgb, "%s/%s-%d-%s.png" % (sys.argv[1], name.replace(" ", "_"), view[0], peeling))
            ref = exact(sc, planes, depth)
            if opaque:
                # the sphere's colour behind what the volume and the planes let through
                from vtk.util.numpy_support import vtk_to_numpy
                hit = vtk_to_numpy(depth).reshape(H, W) < 1.0
                check(hit.sum() > 0.02 * W * H, "%s: the sphere covers %d px" % (name, hit.sum()))
                ref[..., :3] += (1.0 - ref[..., 3:]) * np.where(hit[..., None], SPHERE, 0.0)
            inner = interior(ref[..., 3])
            err = np.abs(rgb.astype(np.float64) / 255.0 - ref[..., :3]).max(axis=2)[inner]
            worst = float(err.max(initial=0))
            label = "%s, view (%g, %g), depth peeling %s" % (name, view[0], view[1], "on" if peeling else "off")
            if peeling:
                check(inner.sum() > 0.1 * W * H and worst <= BOUND and not messages,
                      "%s: %d px, max %.2f/255 (bound %.1f/255), rms %.2f/255, no warning" % (
                          label, inner.sum(), 255 * worst, 255 * BOUND, 255 * np.sqrt((err ** 2).mean())))
            else:
                check(worst > 5 * BOUND and len(messages) == 1,
                      "%s (VTK draws the volume over the planes): max %.1f/255, %d warning: %s" % (
                          label, 255 * worst, len(messages), messages[0][:90] if messages else ""))
# more planes than peels: the pass alpha-blends the layers left over
planes = [((0.0, 0.0, 1.0, -z), (0.2 + 0.6 * z, 0.5, 0.9 - 0.6 * z), 0.25) for z in np.linspace(0.1, 0.9, 9)]
mapper = S.vtkPartialPreIntegrationMapper()
sc = S.Scene(grid, prop, mapper, size=(W, H))
sc.default_view(30, 20, 1.0)
for plane, colour, opacity in planes:
    sc.renderer.AddActor(plane_actor(plane, colour, opacity))
sc.renderer.SetUseDepthPeeling(1)
sc.renderer.SetUseDepthPeelingForVolumes(1)
sc.renderer.SetMaximumNumberOfPeels(2)
sc.renderer.SetOcclusionRatio(0.0)
errors = []


@vtk.calldata_type(vtk.VTK_STRING)
def on_error(obj, event, calldata):
    errors.append(calldata)


out = vtk.vtkOutputWindow.GetInstance()
tag = out.AddObserver(vtk.vtkCommand.ErrorEvent, on_error)
messages.clear()
warned = mapper.AddObserver(vtk.vtkCommand.WarningEvent, on_warning)
sc.window.Render()
sc.window.Render()
mapper.RemoveObserver(warned)
out.RemoveObserver(tag)
rgb, _ = sc.rgb()
ref = exact(sc, planes)
inner = interior(ref[..., 3])
err = np.abs(rgb.astype(np.float64) / 255.0 - ref[..., :3]).max(axis=2)[inner]
check(not errors and rgb.max() > 50 and len(messages) == 1 and "MaximumNumberOfPeels" in messages[0],
      "9 planes, 2 peels (the rest alpha-blended by VTK): no error, one warning naming "
      "MaximumNumberOfPeels (%d), max %.1f/255, rms %.1f/255 (not ordered beyond the peels)" % (
          len(messages), 255 * err.max(), 255 * np.sqrt((err ** 2).mean())))
sys.exit(checks.finish())
