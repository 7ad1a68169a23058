"""The mapper does only the work a scene needs and rebuilds only what changed
(its upload and build counters): no split when no transfer-function node
falls inside a cell's range; a camera move uploads and rebuilds nothing; an
opacity edit re-uploads only the transfer function (and, with a node now
inside the cells, turns the split on); a scalar edit re-uploads the scalars,
not the geometry; the Psi table is uploaded once per change of its size."""
import sys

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
check(not m4.GetLastRenderSplit(), "no split loop when no node falls inside a cell")
counts = lambda: (m4.GetGeometryUploadCount(), m4.GetScalarUploadCount(),
                  m4.GetTransferFunctionUploadCount(), m4.GetPsiTableUploadCount(), m4.GetShaderBuildCount())
c0 = counts()
sc4.camera.Azimuth(10)
sc4.window.Render()
check(counts() == c0, "camera move: nothing uploaded or rebuilt %s" % (counts(),))
prop4.GetScalarOpacity().AddPoint(0.5, 0.9)
sc4.window.Render()
c1 = counts()
check(c1[2] == c0[2] + 1 and c1[:2] == c0[:2] and m4.GetLastRenderSplit(),
      "opacity edit: only the transfer function re-uploaded, split now on %s" % (c1,))
arr = grid.GetPointData().GetScalars()
arr.SetValue(0, arr.GetValue(0) * 0.5)
arr.Modified()
sc4.window.Render()
c2 = counts()
check(c2[1] == c1[1] + 1 and c2[0] == c1[0], "scalar edit: scalars re-uploaded, geometry not %s" % (c2,))
m4.SetPsiTableSize(256)
sc4.window.Render()
m4.SetPsiTableSize(512)
sc4.window.Render()
check(m4.GetPsiTableUploadCount() == c2[3] + 2, "Psi table uploaded once per size change")
sys.exit(checks.finish())
