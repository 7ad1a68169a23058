"""Opaque geometry cut into a coarse (interactive) image: the mapper reads the
opaque depth at each coarse pixel's ray, and the magnified interactive image
with an opaque sphere stays close to the still one. The mapper reports no
error."""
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

actor = S.surface_actor(S.sphere_source((0.5, 0.5, 0.5), 0.25), colour=(1.0, 1.0, 1.0))
sc.renderer.AddActor(actor)
sc.window.SetDesiredUpdateRate(0.0001)  # VTK's still rate
sc.window.Render()
opaque_still = sc.rgb()[0].astype(float)
mapper.SetInteractiveImageSampleDistance(2.0)
sc.window.SetDesiredUpdateRate(15.0)  # an interactor's rate while the mouse moves
sc.window.Render()
opaque_coarse = sc.rgb()[0].astype(float)
check(mapper.GetLastRenderOpaqueDepth(), "opaque geometry seen in the interactive render")
d = np.abs(opaque_coarse - opaque_still) / 255.0
check(d.mean() < 0.01, "interactive image with opaque geometry close to the still one (mean %.4f)" % d.mean())
check(not errors, "no errors")
sys.exit(checks.finish())
