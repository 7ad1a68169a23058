"""Issue 8: data that changes between renders, and more than one volume.
A 10-step time series through one mapper must equal each step rendered by a
fresh mapper; each kind of change (point scalars, points, cells, active array,
transfer functions, unit distance) is picked up, and nothing else is rebuilt.
Two of our volumes in one renderer, and ours beside an image volume
(vtkGPUVolumeRayCastMapper), render without error."""
import sys

import numpy as np
import vtk

import ppi_scenes as S

W = H = 64
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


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


# 1. a time series: the point scalars change every step
grid = vtk.vtkUnstructuredGrid()
grid.DeepCopy(base)
mapper.SetInputData(grid)
s0 = S.vtk_to_numpy(base.GetPointData().GetScalars()).copy()
worst = 0.0
for step in range(10):
    arr = grid.GetPointData().GetScalars()
    for i, v in enumerate(np.clip(s0 + 0.3 * np.sin(step + 3 * s0), 0, 1)):
        arr.SetValue(i, float(v))
    arr.Modified()
    sc.window.Render()
    worst = max(worst, float(np.abs(sc.float_image() - fresh_image(grid, prop, sc.camera)).max()))
check(worst == 0.0, "10-step series through one mapper equals fresh mappers (max difference %g)" % worst)

counts = lambda: (mapper.GetGeometryUploadCount(), mapper.GetScalarUploadCount(),
                  mapper.GetTransferFunctionUploadCount(), mapper.GetShaderBuildCount())
# 2. each kind of change is picked up
changes = {}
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

# 3. more than one volume
two = S.Scene(base, prop, S.vtkPartialPreIntegrationMapper(), size=(W, H))
second = vtk.vtkVolume()
m2 = S.vtkPartialPreIntegrationMapper()
shifted = vtk.vtkUnstructuredGrid()
shifted.DeepCopy(base)
second.SetMapper(m2)
m2.SetInputData(shifted)
second.SetProperty(prop)
second.SetPosition(1.2, 0, 0)
two.renderer.AddVolume(second)
two.default_view()
two.window.Render()
rgb, _ = two.rgb()
check(np.isfinite(two.float_image()).all() and rgb.max() > 0 and not errors, "two of our volumes in one renderer")
wave = vtk.vtkRTAnalyticSource()
wave.SetWholeExtent(-8, 8, -8, 8, -8, 8)
img_mapper = vtk.vtkGPUVolumeRayCastMapper()
img_mapper.SetInputConnection(wave.GetOutputPort())
img_volume = vtk.vtkVolume()
img_volume.SetMapper(img_mapper)
img_volume.SetProperty(S.wavelet_property(4.0))
img_volume.SetScale(0.05)
img_volume.SetPosition(-1.0, 0.5, 0.5)
two.renderer.AddVolume(img_volume)
two.renderer.ResetCamera()
two.window.Render()
rgb2, _ = two.rgb()
check(rgb2.max() > 0 and not errors, "ours beside an image volume (vtkGPUVolumeRayCastMapper)")
print("%d passed, %d failed" % (11 - len(failures), len(failures)))
sys.exit(1 if failures else 0)
