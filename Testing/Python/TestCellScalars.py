"""Cell scalars (homogeneous cells): the mapper takes its cell-data path
(GetLastRenderCellScalars) and the image is within 1/255 of the exact CPU
reference."""
import sys

import vtk

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
grid = S.random_mesh()
print("random Delaunay mesh: %d tetrahedra" % grid.GetNumberOfCells())
W = H = 96

p2c = vtk.vtkPointDataToCellData()
p2c.SetInputData(grid)
p2c.Update()
cgrid = vtk.vtkUnstructuredGrid()
cgrid.DeepCopy(p2c.GetOutput())
prop3 = S.simple_property(((0.0, 0.1), (1.0, 0.8)), unit_distance=0.3)
m3 = S.vtkPartialPreIntegrationMapper()
sc3 = S.Scene(cgrid, prop3, m3, size=(W, H))
sc3.default_view(dolly=1.1)
ex3 = sc3.exact()
sc3.window.Render()
e = S.errors(sc3.float_image(), ex3)
check(m3.GetLastRenderCellScalars() and e["max"] <= 1 / 255.0, "cell-data path used, max error %.2g" % e["max"])
sys.exit(checks.finish())
