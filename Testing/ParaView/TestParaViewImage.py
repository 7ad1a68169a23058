"""pvpython: the plugin's "Partial Pre-Integration" representation renders the
default scene like the baseline (strict comparison), pixel for pixel like the
mapper does in plain VTK, and its settings reach the mapper.
Usage: pvpython TestParaViewImage.py PLUGIN.so BASELINE.png TEMPDIR"""
import os
import sys

import ppi_paraview as P
from ppi_paraview import S

plugin, baseline, temp = sys.argv[1:4]
messages = P.Messages()
P.load_plugin(plugin, globals())
check = P.Checks("TestParaViewImage")

v, source, display = P.wavelet_scene()
mapper = P.mapper(display)
check(display.IntegrationMode == "Partial Pre-Integration" and display.PsiTableSize == 512,
      "property defaults IntegrationMode=%s PsiTableSize=%s" % (display.IntegrationMode,
                                                                 display.PsiTableSize))
image = P.screenshot(v, os.path.join(temp, "TestParaViewImage.png"))
check(mapper.GetIntegrationMode() == 1 and mapper.GetPsiTableSize() == 512,
      "the mapper got the defaults (%d, %d)" % (mapper.GetIntegrationMode(),
                                               mapper.GetPsiTableSize()))
check(mapper.GetNumberOfCellsRendered() == 5 * 20 ** 3,
      "the mapper drew %d cells" % mapper.GetNumberOfCellsRendered())
error = S.compare_with_baseline(image, baseline)
check(error <= S.IMAGE_THRESHOLD, "image error %g against %s" % (error, baseline))

# The same scene through the mapper in plain VTK (ppi_scenes.Scene) must give
# the same pixels: the representation adds nothing and loses nothing.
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

# Average mode: reaches the mapper and gives another image, which the
# comparison must reject.
display.IntegrationMode = "Average"
average = P.screenshot(v, os.path.join(temp, "TestParaViewImage-average.png"))
check(mapper.GetIntegrationMode() == 0, "IntegrationMode=Average reached the mapper")
average_error = S.compare_with_baseline(average, baseline)
check(average_error > S.IMAGE_THRESHOLD, "Average image rejected (error %g)" % average_error)

display.IntegrationMode = "Partial Pre-Integration"
display.PsiTableSize = 64
P.screenshot(v, os.path.join(temp, "TestParaViewImage-psi64.png"))
check(mapper.GetPsiTableSize() == 64, "PsiTableSize=64 reached the mapper")

errors = messages.take()
check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:3]))
check.finish()
