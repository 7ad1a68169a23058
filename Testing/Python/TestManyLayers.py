"""Thousands of layers along a ray: the float colour accumulation (RGBA32F,
premultiplied "over" blending, one blend per piece) stays within 1/1024 of
the exact integral when each ray crosses thousands of cells. A column of
1500 unit cubes (7500 tetrahedra) seen end on in parallel projection: every
ray through the column crosses about 3000 cells; the field varies along it
so every layer differs.
Usage: TestManyLayers.py"""
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
K = 1500
source = vtk.vtkCellTypeSource()
source.SetCellType(vtk.VTK_TETRA)
source.SetBlocksDimensions(1, 1, K)
source.Update()
grid = vtk.vtkUnstructuredGrid()
grid.DeepCopy(source.GetOutput())
z = vtk_to_numpy(grid.GetPoints().GetData())[:, 2].astype(np.float64)
s = numpy_to_vtk(0.5 + 0.5 * np.sin(z * 0.7), deep=True)
s.SetName("s")
grid.GetPointData().SetScalars(s)
prop = S.simple_property(opacity_values=((0.0, 0.0005), (1.0, 0.002)), unit_distance=1.0)
sc = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(48, 48))
cam = sc.camera
cam.ParallelProjectionOn()
cam.SetFocalPoint(0.5, 0.5, K / 2.0)
cam.SetPosition(0.5 + 0.25, 0.5 + 0.4, K + 10.0)  # end on, oblique enough to cross the diagonal faces
cam.SetViewUp(0, 1, 0)
cam.SetParallelScale(0.8)
sc.renderer.ResetCameraClippingRange()
sc.window.Render()
img = sc.float_image()
exact = sc.exact()
both = (img[..., 3] > 0) & (exact[..., 3] > 0)
err = float(np.abs(img - exact).max(axis=2)[both].max(initial=0.0))
checks.check(both.sum() > 300, "the column covers %d pixels" % both.sum())
checks.check(exact[..., 3].max() > 0.5, "the column is thick: alpha up to %.2f" % exact[..., 3].max())
checks.check(sc.mapper.GetNumberOfPiecesRendered() >= 5 * K,
             "%d pieces drawn (about 3000 along each ray)" % sc.mapper.GetNumberOfPiecesRendered())
checks.check(err <= 1 / 1024.0, "float max error %.2e <= 1/1024 over thousands of layers" % err)
sys.exit(checks.finish())
