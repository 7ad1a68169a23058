"""The sample-distance settings: InteractiveImageSampleDistance 1 turns the
interactive trade off (an interactive render is then the still image, bit
for bit), and ImageSampleDistance applies to still renders (3: an image of a
third of the window's size). The mapper reports no error."""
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

mapper.SetInteractiveImageSampleDistance(1.0)
sc.window.SetDesiredUpdateRate(15.0)  # an interactor's rate while the mouse moves
sc.window.Render()
check(mapper.GetLastImageSampleDistance() == 1.0 and np.array_equal(sc.float_image(), still),
      "InteractiveImageSampleDistance 1 turns the trade off")
mapper.SetImageSampleDistance(3.0)
sc.window.SetDesiredUpdateRate(0.0001)
sc.window.Render()
check(tuple(mapper.GetLastImageSize()) == ((W + 2) // 3, (H + 2) // 3), "ImageSampleDistance 3 applies to still renders")
check(not errors, "no errors")
sys.exit(checks.finish())
