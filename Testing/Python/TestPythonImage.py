"""Baseline-image test from Python: the default scene through
vtkPartialPreIntegrationMapper must match the C++ test's baseline strictly.
Usage: TestPythonImage.py BASELINE.png TEMPDIR"""
import os
import sys

import ppi_scenes as S

baseline, temp = sys.argv[1], sys.argv[2]
scene = S.Scene(S.wavelet(), S.wavelet_property(), S.vtkPartialPreIntegrationMapper())
scene.default_view()
scene.window.Render()
rgb, image = scene.rgb()
S.write_png(rgb, os.path.join(temp, "TestPythonImage.png"))
error = S.compare_with_baseline(image, baseline)
print("TestPythonImage: image error %g (threshold %g)" % (error, S.IMAGE_THRESHOLD))
# the same check must reject the image flipped upside down
flipped = S.vtk.vtkImageFlip()
flipped.SetInputData(image)
flipped.SetFilteredAxis(1)
flipped.Update()
flip_error = S.compare_with_baseline(flipped.GetOutput(), baseline)
print("flipped image error %g" % flip_error)
sys.exit(0 if error <= S.IMAGE_THRESHOLD < flip_error else 1)
