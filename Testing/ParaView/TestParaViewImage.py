"""pvpython: the plugin's "Partial Pre-Integration" representation renders the
default scene (all its cells) like the baseline (strict comparison), and the
same scene through the mapper in plain VTK matches that baseline too: the
representation adds nothing and loses nothing. No VTK error is printed.
Usage: pvpython TestParaViewImage.py PLUGIN.so BASELINE.png TEMPDIR"""
import os
import sys

import ppi_paraview as P
from ppi_check import Checks
from ppi_paraview import S

plugin, baseline, temp = sys.argv[1:4]
messages = P.Messages()
P.load_plugin(plugin, globals())
checks = Checks()
check = checks.check

v, source, display = P.wavelet_scene()
mapper = P.mapper(display)
image = P.screenshot(v, os.path.join(temp, "TestParaViewImage.png"))
check(mapper.GetNumberOfCellsRendered() == 5 * 20 ** 3,
      "the mapper drew %d cells" % mapper.GetNumberOfCellsRendered())
error = S.compare_with_baseline(image, baseline)
check(error <= S.IMAGE_THRESHOLD, "image error %g against %s" % (error, baseline))

# The same scene through the mapper in plain VTK (ppi_scenes.Scene) must give
# the same pixels.
scene = S.Scene(S.wavelet(), S.wavelet_property(), S.vtkPartialPreIntegrationMapper(),
                size=P.IMAGE_SIZE)
camera = scene.camera
camera.SetPosition(*P.CAMERA["CameraPosition"])
camera.SetFocalPoint(*P.CAMERA["CameraFocalPoint"])
camera.SetViewUp(*P.CAMERA["CameraViewUp"])
camera.SetViewAngle(P.CAMERA["CameraViewAngle"])
scene.renderer.ResetCameraClippingRange()
scene.window.Render()
vtk_rgb, vtk_image = scene.rgb()
S.write_png(vtk_rgb, os.path.join(temp, "TestParaViewImage-vtk.png"))
vtk_error = S.compare_with_baseline(vtk_image, baseline)
check(vtk_error <= S.IMAGE_THRESHOLD, "plain VTK image error %g against the baseline" % vtk_error)

errors = messages.take()
check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:3]))
P.finish(checks)
