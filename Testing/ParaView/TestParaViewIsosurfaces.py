"""pvpython: isosurfaces in the volume from ParaView. The "Partial
Pre-Integration" display has IsosurfacesInVolume (off), IsosurfaceValues
(one, the middle of RTData's range, as the stock image volume display),
IsosurfaceOpacity (0.5), BlendMode ("Composite") and Shade (off), and the
mapper draws no surface;
turning it on with two values of RTData reaches the volume property and the
mapper, which draws both, and its float image is within 1/1024 of the exact
reference with the same surfaces (vtkPartialPreIntegrationReference on the
mapper's input, property and camera); the picture differs from the one
without surfaces. Shade lights them with the view's lights; BlendMode
"Isosurface" draws them alone (fewer pieces than cells). No VTK error.
Writes TEMPDIR/TestParaViewIsosurfaces*.png.
Usage: pvpython TestParaViewIsosurfaces.py PLUGIN.so TEMPDIR"""
import os
import sys

import numpy as np
import ppi_paraview as P
from ppi_check import Checks
from ppi_paraview import S
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, temp = sys.argv[1:3]
messages = P.Messages()
P.load_plugin(plugin, globals())
checks = Checks()
check = checks.check
VALUES = [160.0, 215.0]

v, source, display = P.wavelet_scene()
mapper = P.mapper(display)
rep = P.vtk_representation(display)
view_object = v.GetClientSideObject()  # the vtkPVRenderView (builtin session)
plain = P.screenshot(v, os.path.join(temp, "TestParaViewIsosurfaces-none.png"))
check(display.IsosurfacesInVolume == 0 and len(display.IsosurfaceValues) == 1
      and abs(display.IsosurfaceOpacity - 0.5) < 1e-12 and display.BlendMode == "Composite"
      and display.Shade == 0 and mapper.GetLastRenderIsosurfaces() == 0,
      "defaults: IsosurfacesInVolume %s, IsosurfaceValues %s, IsosurfaceOpacity %s, BlendMode %s, "
      "Shade %s; %d surfaces drawn"
      % (display.IsosurfacesInVolume, list(display.IsosurfaceValues), display.IsosurfaceOpacity,
         display.BlendMode, display.Shade, mapper.GetLastRenderIsosurfaces()))
plain = vtk_to_numpy(plain.GetPointData().GetScalars()).astype(int)

display.IsosurfaceValues = VALUES
display.IsosurfacesInVolume = 1
image = P.screenshot(v, os.path.join(temp, "TestParaViewIsosurfaces.png"))
prop = rep.GetActor().GetProperty()
contours = prop.GetIsoSurfaceValues()
got = [contours.GetValue(k) for k in range(contours.GetNumberOfContours())]
check(got == VALUES and mapper.GetIsosurfacesInVolume() and mapper.GetLastRenderIsosurfaces() == 2,
      "IsosurfaceValues %s reached the volume property (%s); the mapper drew %d surfaces"
      % (VALUES, got, mapper.GetLastRenderIsosurfaces()))
picture = vtk_to_numpy(image.GetPointData().GetScalars()).astype(int)
check(np.abs(picture - plain).max() > 20, "the picture changes with the surfaces (by %d/255)"
      % np.abs(picture - plain).max())


def against_reference(what, lights=None, blend=0):
    window = view_object.GetRenderWindow()
    arr = S.vtk.vtkFloatArray()
    if not mapper.GetLastImage(window, arr):
        check(False, "%s: no float image" % what)
        return
    w, h = mapper.GetLastImageSize()
    ours = vtk_to_numpy(arr).reshape(h, w, 4).copy()
    reference = S.vtkPartialPreIntegrationReference()
    reference.SetArrayName("RTData")
    reference.IsosurfacesInVolumeOn()
    reference.SetBlendMode(blend)
    reference.SetLights(lights)
    out = S.vtk.vtkFloatArray()
    grid = mapper.GetInput()
    camera = view_object.GetActiveCamera()
    reference.Render(grid, prop, camera, w, h, out)
    exact = vtk_to_numpy(out).reshape(h, w, 4).copy()
    e = S.float_errors(ours, exact, grid, camera, values=VALUES)
    check(e["max"] <= 1 / 1024.0 and e["ties"] <= max(2, 0.01 * e["covered"]),
          "%s: float max %.2e against the exact reference (%d ties of %d px)"
          % (what, e["max"], e["ties"], e["covered"]))


against_reference("two surfaces in the volume")

display.Shade = 1
P.screenshot(v, os.path.join(temp, "TestParaViewIsosurfaces-shade.png"))
renderer = view_object.GetRenderer()
check(prop.GetShade() == 1 and mapper.GetLastRenderLights() > 0,
      "Shade reached the volume property; the surfaces were lit by %d light(s)" % mapper.GetLastRenderLights())
against_reference("lit by the view's lights", lights=renderer.GetLights())
display.Shade = 0

display.IsosurfacesInVolume = 0
display.BlendMode = "Isosurface"
P.screenshot(v, os.path.join(temp, "TestParaViewIsosurfaces-blend.png"))
check(mapper.GetBlendMode() == 5 and mapper.GetLastRenderIsosurfaces() == 2
      and 0 < mapper.GetNumberOfPiecesRendered() < mapper.GetNumberOfCellsRendered(),
      "BlendMode Isosurface reached the mapper: the surfaces alone, %d pieces for %d cells"
      % (mapper.GetNumberOfPiecesRendered(), mapper.GetNumberOfCellsRendered()))
against_reference("the surfaces alone", blend=5)

errors = messages.take()
check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:3]))
P.finish(checks)
