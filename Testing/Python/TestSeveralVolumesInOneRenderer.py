"""More than one volume in one renderer: two of our volumes (two mappers, one
shifted) render a finite, non-black image, and so does ours beside an image
volume drawn by vtkGPUVolumeRayCastMapper; our mappers report no error."""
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
errors = []
m1 = S.vtkPartialPreIntegrationMapper()
m2 = S.vtkPartialPreIntegrationMapper()
for m in (m1, m2):
    m.AddObserver(vtk.vtkCommand.ErrorEvent, lambda *a: errors.append(1))

two = S.Scene(base, prop, m1, size=(W, H))
second = vtk.vtkVolume()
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
sys.exit(checks.finish())
