"""The visibility order is reused while the view and the cells are unchanged
(GetSortCount): the same view rendered again does not sort and gives the same
image; an opacity edit does not sort; the smallest camera move sorts again."""
import sys

import numpy as np

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
grid = S.random_mesh()
print("random Delaunay mesh: %d tetrahedra" % grid.GetNumberOfCells())
W = H = 96

prop4 = S.simple_property(((-1.0, 0.1), (2.0, 0.6)))  # no node inside any cell's range
m4 = S.vtkPartialPreIntegrationMapper()
sc4 = S.Scene(grid, prop4, m4, size=(W, H))
sc4.default_view()
sc4.window.Render()
sc4.camera.Azimuth(10)
sc4.window.Render()
sorts = m4.GetSortCount()
image = sc4.float_image()
sc4.window.Render()
check(m4.GetSortCount() == sorts and np.array_equal(sc4.float_image(), image),
      "the same view again: no sort (order reused), the same image")
prop4.GetScalarOpacity().AddPoint(0.5, 0.9)
sc4.window.Render()
check(m4.GetSortCount() == sorts, "opacity edit: no sort")
sc4.camera.Azimuth(1e-3)
sc4.window.Render()
check(m4.GetSortCount() == sorts + 1, "camera nudged: sorted again")
sys.exit(checks.finish())
