"""A translucent sphere inside a volume: the image is finite and not black,
and the volume is not cut (translucent surfaces do not write the depth the
mapper reads, so GetLastRenderOpaqueDepth is off), the documented behaviour."""
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

W = H = 128
checks = Checks()
grid = S.random_mesh(n_points=600, seed=3)
prop = S.simple_property(((0.0, 0.2), (1.0, 0.9)), unit_distance=0.15)

actor = S.surface_actor(S.sphere_source((0.5, 0.5, 0.5), 0.28), opacity=0.5)

sc = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(W, H))
sc.renderer.AddActor(actor)
sc.default_view()
sc.window.Render()
img = sc.float_image()
rgb, _ = sc.rgb()
checks.check(bool(np.isfinite(img).all()) and not sc.mapper.GetLastRenderOpaqueDepth() and rgb.max() > 0,
             "translucent sphere: rendered, not cut (translucent surfaces do not write depth for us)")
sys.exit(checks.finish())
