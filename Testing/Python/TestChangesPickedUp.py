"""Each kind of change to the data or the transfer function between renders is
picked up (the image equals a fresh mapper's) and only what changed is
rebuilt (the mapper's upload and build counters): moved points re-upload the
geometry; removed cells and a switched active array are picked up; a colour
map edit and a unit distance change re-upload only the transfer function; a
camera move rebuilds nothing. The mapper reports no error."""
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

W = H = 64
checks = Checks()
check = checks.check

base = S.random_mesh(n_points=300, seed=5)
prop = S.simple_property(((0.0, 0.1), (1.0, 0.7)), unit_distance=0.3)
mapper = S.vtkPartialPreIntegrationMapper()
errors = []
mapper.AddObserver(vtk.vtkCommand.ErrorEvent, lambda *a: errors.append(1))
sc = S.Scene(base, prop, mapper, size=(W, H))
sc.default_view()


def fresh_image(grid, prop, camera):
    f = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(W, H))
    f.camera.DeepCopy(camera)
    f.window.Render()
    return f.float_image()


grid = vtk.vtkUnstructuredGrid()
grid.DeepCopy(base)
mapper.SetInputData(grid)
sc.window.Render()

counts = lambda: (mapper.GetGeometryUploadCount(), mapper.GetScalarUploadCount(),
                  mapper.GetTransferFunctionUploadCount(), mapper.GetShaderBuildCount())
c0 = counts()
pts = grid.GetPoints()
for i in range(pts.GetNumberOfPoints()):
    p = pts.GetPoint(i)
    pts.SetPoint(i, p[0] * 1.1, p[1], p[2])
pts.Modified()
sc.window.Render()
c1 = counts()
check(c1[0] == c0[0] + 1 and np.array_equal(sc.float_image(), fresh_image(grid, prop, sc.camera)),
      "points moved: geometry re-uploaded, image equals a fresh mapper's")
cells = vtk.vtkUnstructuredGrid()
cells.DeepCopy(grid)
keep = vtk.vtkCellArray()
for c in range(0, grid.GetNumberOfCells(), 2):
    keep.InsertNextCell(grid.GetCell(c))
grid.SetCells(vtk.VTK_TETRA, keep)
sc.window.Render()
check(mapper.GetNumberOfCellsRendered() <= (cells.GetNumberOfCells() + 1) // 2 and
      np.array_equal(sc.float_image(), fresh_image(grid, prop, sc.camera)), "cells removed: picked up")
other = vtk.vtkFloatArray()
other.SetName("other")
for i in range(grid.GetNumberOfPoints()):
    other.InsertNextValue(float(grid.GetPoint(i)[2]))
grid.GetPointData().AddArray(other)
grid.GetPointData().SetActiveScalars("other")
sc.window.Render()
check(np.array_equal(sc.float_image(), fresh_image(grid, prop, sc.camera)), "active array switched: picked up")
c2 = counts()
prop.GetRGBTransferFunction().AddRGBPoint(0.5, 0, 1, 0)
sc.window.Render()
c3 = counts()
check(c3[2] == c2[2] + 1 and c3[:2] == c2[:2] and np.array_equal(sc.float_image(), fresh_image(grid, prop, sc.camera)),
      "colour map edited: only the transfer function re-uploaded")
prop.SetScalarOpacityUnitDistance(0.1)
sc.window.Render()
c4 = counts()
check(c4[2] == c3[2] + 1 and c4[:2] == c3[:2] and np.array_equal(sc.float_image(), fresh_image(grid, prop, sc.camera)),
      "unit distance changed: only the transfer function re-uploaded")
sc.camera.Azimuth(15)
sc.window.Render()
check(counts() == c4, "camera moved: nothing rebuilt %s -> %s" % (c4, counts()))
check(not errors, "no error reported (%d)" % len(errors))
sys.exit(checks.finish())
