"""Baseline-image test from Python: the default scene through
vtkPartialPreIntegrationMapper must match the C++ test's baseline strictly,
and the same comparison must reject the image flipped upside down (so it is
strict enough to tell).
Usage: TestPythonImage.py BASELINE.png TEMPDIR"""
import os
import sys

import ppi_scenes as S
from ppi_check import Checks

baseline, temp = sys.argv[1], sys.argv[2]
scene = S.Scene(S.wavelet(), S.wavelet_property(), S.vtkPartialPreIntegrationMapper())
scene.default_view()
scene.window.Render()
rgb, image = scene.rgb()
S.write_png(rgb, os.path.join(temp, "TestPythonImage.png"))
checks = Checks()
error = S.compare_with_baseline(image, baseline)
checks.check(error <= S.IMAGE_THRESHOLD, "image error %g against %s (threshold %g)" % (error, baseline, S.IMAGE_THRESHOLD))
# the same check must reject the image flipped upside down
flipped = S.vtk.vtkImageFlip()
flipped.SetInputData(image)
flipped.SetFilteredAxis(1)
flipped.Update()
flip_error = S.compare_with_baseline(flipped.GetOutput(), baseline)
checks.check(S.IMAGE_THRESHOLD < flip_error, "the image flipped upside down is rejected: error %g" % flip_error)
sys.exit(checks.finish())
