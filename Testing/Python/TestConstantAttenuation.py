"""A constant opacity transfer function: the mapper takes the closed form
Psi(a, a) instead of the Psi table (GetLastRenderConstantAttenuation) and the
image is within 1/255 of the exact CPU reference."""
import sys

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
grid = S.random_mesh()
print("random Delaunay mesh: %d tetrahedra" % grid.GetNumberOfCells())
W = H = 96

prop2 = S.simple_property(((0.0, 0.3), (1.0, 0.3)))
m2 = S.vtkPartialPreIntegrationMapper()
sc2 = S.Scene(grid, prop2, m2, size=(W, H))
sc2.default_view(dolly=1.1)
ex2 = sc2.exact()
sc2.window.Render()
e = S.errors(sc2.float_image(), ex2)
check(m2.GetLastRenderConstantAttenuation() and e["max"] <= 1 / 255.0,
      "constant attenuation path used, max error %.2g" % e["max"])
sys.exit(checks.finish())
