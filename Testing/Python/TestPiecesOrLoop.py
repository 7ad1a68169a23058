"""Only the work the scene requires: cut cells are split into pieces while they
are few (a 3-node RGB map on the wavelet: about 1.9 pieces per cell) and drawn
once with the fragment shader's loop over the nodes where they would be many
(ParaView's default Cool to Warm, Diverging: about 7 per cell); either way the
float image is within 1/1024 of the exact reference on every pixel both cover,
and forcing the other way (MaximumPiecesPerCell 1e9 / 0) gives the same image
to within 1/4096.
Usage: TestPiecesOrLoop.py"""
import sys

import numpy as np

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
grid = S.wavelet(13)
for space, split in (("RGB", True), ("Diverging", False)):
    prop = S.wavelet_colour_map(S.COOL_TO_WARM, space)
    mapper = S.vtkPartialPreIntegrationMapper()
    sc = S.Scene(grid, prop, mapper, size=(160, 120))
    sc.default_view()
    sc.window.Render()
    image = sc.float_image()
    exact = sc.exact()
    e = S.float_errors(image, exact, grid, sc.camera)
    check(mapper.GetLastRenderSplit() == split,
          "Cool to Warm in %s: %s by default (%d pieces for %d cells)" % (
              space, "pieces" if mapper.GetLastRenderSplit() else "the fragment loop",
              mapper.GetNumberOfPiecesRendered(), mapper.GetNumberOfCellsRendered()))
    check(e["max"] <= 1 / 1024.0 and e["covered"] > 5000,
          "Cool to Warm in %s: max %.3g/1024 over %d pixels" % (space, 1024 * e["max"], e["covered"]))
    mapper.SetMaximumPiecesPerCell(0.0 if split else 1e9)
    sc.window.Render()
    other = sc.float_image()
    check(mapper.GetLastRenderSplit() != split and np.abs(other - image).max() <= 1 / 4096.0,
          "Cool to Warm in %s, the other way (%s): within %.3g/4096 of the default's image" % (
              space, "pieces" if mapper.GetLastRenderSplit() else "the fragment loop",
              4096 * np.abs(other - image).max()))
sys.exit(checks.finish())
