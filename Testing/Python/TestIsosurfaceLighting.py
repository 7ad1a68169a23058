"""With the volume property's Shade on, the isosurfaces are lit (Phong with
the cell's scalar gradient as the normal, ppi::ShadeSurface) by the
renderer's lights: VTK's automatic headlight, a light kit (key, fill, two
back lights and a headlight; in perspective and parallel projection), and a
coloured scene light that is positional
(lit as a directional light from its position to its focal point, with one
warning). Each: GetLastRenderLights() is the number of lights, the float
image is within 1/1024 of the exact reference lit by the same lights (the CPU
evaluation of the same shading) on every pixel both cover that is no tie
(ppi_scenes.float_errors), and lighting changes the image (by more than 0.05 against
the unlit surfaces). Shade off again: the unlit image, bit for bit.
Usage: TestIsosurfaceLighting.py [TEMPDIR]"""
import os
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

temp = sys.argv[1] if len(sys.argv) > 1 else "."
W = H = 160
checks = Checks()
check = checks.check
grid = S.random_mesh(n_points=800, seed=5)
prop = S.simple_property(((0.0, 0.1), (1.0, 0.4)), unit_distance=0.3)
prop.SetAmbient(0.15)
prop.SetDiffuse(0.75)
prop.SetSpecular(0.4)
prop.SetSpecularPower(20)
VALUES = [0.45, 0.62]
S.set_isosurfaces(prop, VALUES)
warnings = []


def scene(parallel):
    mapper = S.vtkPartialPreIntegrationMapper()
    mapper.IsosurfacesInVolumeOn()
    mapper.SetIsosurfaceOpacity(0.6)
    mapper.AddObserver("WarningEvent", lambda obj, event: warnings.append(event))
    sc = S.Scene(grid, prop, mapper, size=(W, H))
    sc.camera.SetParallelProjection(parallel)
    sc.default_view(azimuth=30, elevation=20, dolly=1.2)
    return sc


def headlight(sc):
    return 1


def light_kit(sc):
    kit = vtk.vtkLightKit()
    kit.AddLightsToRenderer(sc.renderer)
    return sc.renderer.GetLights().GetNumberOfItems()


def positional(sc):
    light = vtk.vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPositional(True)
    light.SetPosition(2.0, 1.5, 2.5)
    light.SetFocalPoint(0.5, 0.5, 0.5)
    light.SetDiffuseColor(1.0, 0.8, 0.6)
    light.SetIntensity(0.9)
    sc.renderer.AddLight(light)
    return 1


for name, lights, parallel in (("headlight", headlight, False), ("light kit", light_kit, False),
                               ("light kit, parallel", light_kit, True),
                               ("positional scene light", positional, False)):
    sc = scene(parallel)
    expected = lights(sc)
    prop.ShadeOff()
    sc.window.Render()
    unlit = sc.float_image()
    prop.ShadeOn()
    before = len(warnings)
    sc.window.Render()
    sc.window.Render()
    lit = sc.float_image()
    used = sc.mapper.GetLastRenderLights()
    reference = S.vtkPartialPreIntegrationReference()
    reference.IsosurfacesInVolumeOn()
    reference.SetIsosurfaceOpacity(0.6)
    reference.SetLights(sc.renderer.GetLights())
    out = vtk.vtkFloatArray()
    reference.Render(grid, prop, sc.camera, W, H, out)
    exact = S.vtk_to_numpy(out).reshape(H, W, 4).copy()
    e = S.float_errors(lit, exact, grid, sc.camera, values=VALUES)
    effect = float(np.abs(lit - unlit).max())
    warned = len(warnings) - before
    check(used == expected and e["max"] <= 1 / 1024.0 and e["ties"] <= max(2, 0.01 * e["covered"])
          and effect > 0.05 and warned == (1 if name.startswith("positional") else 0),
          "%-24s %d light(s) used (of %d), float max %.2e (%d ties of %d px), lighting changes the image "
          "by %.3f, %d warning(s)" % (name, used, expected, e["max"], e["ties"], e["covered"], effect, warned))
    prop.ShadeOff()
    sc.window.Render()
    check(np.array_equal(sc.float_image(), unlit) and sc.mapper.GetLastRenderLights() == 0,
          "%-24s Shade off again: the unlit image, bit for bit" % name)
    S.write_png(np.concatenate([exact[..., :3], lit[..., :3], unlit[..., :3]], axis=1),
                os.path.join(temp, "TestIsosurfaceLighting_%s.png" % name.replace(",", "").replace(" ", "_")))
sys.exit(checks.finish())
