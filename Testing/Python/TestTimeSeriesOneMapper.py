"""Data that changes between renders: a 10-step time series (the point
scalars change every step) rendered through one mapper must equal, bit for
bit, each step rendered by a fresh mapper, and the mapper reports no error."""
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
check(not errors, "no error reported (%d)" % len(errors))
sys.exit(checks.finish())
