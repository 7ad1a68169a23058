"""Opacity 1 everywhere, under both attenuation conventions (linear and
logarithmic) and both integrations (table and Exact): the image is finite
(never NaN or Inf, although the logarithmic convention maps opacity 1 to
infinite attenuation) and within 1/255 of the exact CPU reference; under the
logarithmic convention every covered pixel is opaque."""
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
grid = S.random_mesh()
print("random Delaunay mesh: %d tetrahedra" % grid.GetNumberOfCells())
W = H = 96

for conv in (0, 1):
    prop1 = S.simple_property(((0.0, 1.0), (1.0, 1.0)), unit_distance=0.2)
    m1 = S.vtkPartialPreIntegrationMapper()
    m1.SetAttenuationConvention(conv)
    sc1 = S.Scene(grid, prop1, m1, size=(W, H))
    sc1.default_view(dolly=1.1)
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetAttenuationConvention(conv)
    out = vtk.vtkFloatArray()
    ref.Render(grid, prop1, sc1.camera, W, H, out)
    ex1 = S.vtk_to_numpy(out).reshape(H, W, 4)
    for mode in (1, 2):
        m1.SetIntegrationMode(mode)
        sc1.window.Render()
        img = sc1.float_image()
        e = S.errors(img, ex1)
        name = "opacity 1, %s convention, %s" % ("linear" if conv == 0 else "logarithmic", "table" if mode == 1 else "exact")
        check(bool(np.isfinite(img).all()) and e["max"] <= 1 / 255.0, "%s: finite, max error %.2g" % (name, e["max"]))
    if conv == 1:
        covered = ex1[..., 3] > 0
        check(bool((img[..., 3][covered] > 0.999).all()), "logarithmic convention: opacity 1 renders opaque")
sys.exit(checks.finish())
