"""Interactive renders trade image resolution for speed: with the window's
desired update rate at or above InteractiveUpdateRate (as VTK's interactors
set it while the mouse moves) the volume is rendered at
1/InteractiveImageSampleDistance (default 2) of the resolution and magnified;
still renders are untouched. Checks the sample distance and image size each
render uses, that the coarse image is finite and is the full-resolution
image sampled at its pixel centres (each coarse pixel is an exact ray), that
the magnified window image stays close to the still one, that a still render
after an interactive one is bit-identical to the first, and that the mapper
reports no error."""
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

W, H = 120, 90
checks = Checks()
check = checks.check

grid = S.random_mesh(n_points=400, seed=3)
prop = S.simple_property(((0.0, 0.2), (0.5, 0.9), (1.0, 0.4)), unit_distance=0.3)
mapper = S.vtkPartialPreIntegrationMapper()
errors = []
mapper.AddObserver(vtk.vtkCommand.ErrorEvent, lambda *a: errors.append(1))
sc = S.Scene(grid, prop, mapper, size=(W, H))
sc.default_view()

sc.window.SetDesiredUpdateRate(0.0001)  # VTK's still rate
sc.window.Render()
still = sc.float_image()
still_rgb = sc.rgb()[0].astype(float)
check(mapper.GetLastImageSampleDistance() == 1.0 and tuple(mapper.GetLastImageSize()) == (W, H),
      "still render: sample distance 1, image %s" % (tuple(mapper.GetLastImageSize()),))

sc.window.SetDesiredUpdateRate(15.0)  # an interactor's rate while the mouse moves
sc.window.Render()
coarse = sc.float_image()
coarse_rgb = sc.rgb()[0].astype(float)
size = tuple(mapper.GetLastImageSize())
check(mapper.GetLastImageSampleDistance() == 2.0 and size == ((W + 1) // 2, (H + 1) // 2),
      "interactive render: sample distance 2, image %s" % (size,))
check(bool(np.isfinite(coarse).all()), "interactive image is finite")
# coarse pixel (i, j) is the ray through full-resolution pixel corner (2i+1, 2j+1):
# compare with the exact reference rendered at the coarse size
ref = S.vtkPartialPreIntegrationReference()
out = vtk.vtkFloatArray()
ref.Render(grid, prop, sc.camera, size[0], size[1], out)
exact_coarse = S.vtk_to_numpy(out).reshape(size[1], size[0], 4)
err = float(np.abs(coarse - exact_coarse).max())
check(err < 2e-3, "each coarse pixel is an exact ray: max error %.2e against the reference at %dx%d" % (err, size[0], size[1]))
diff = np.abs(coarse_rgb - still_rgb) / 255.0
check(diff.mean() < 0.01 and diff.max() > 0.0,
      "magnified interactive image close to the still one (mean %.4f, max %.3f) but not identical" % (diff.mean(), diff.max()))

sc.window.SetDesiredUpdateRate(0.0001)
sc.window.Render()
again = sc.float_image()
check(np.array_equal(again, still), "still render after an interactive one is bit-identical")
check(not errors, "no errors")
sys.exit(checks.finish())
