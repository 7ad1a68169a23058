"""A smooth colour map of 256 nodes: cells are split only at the nodes where
the function bends (ppi::KeyNodes, 1/2048 in colour), so the mapper draws
fewer than 3 pieces per cell, and the image is still within 1/255 of the
exact CPU reference (which integrates every node)."""
import sys

import numpy as np

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
grid = S.random_mesh()
print("random Delaunay mesh: %d tetrahedra" % grid.GetNumberOfCells())
W = H = 96

prop5 = S.simple_property(((0.0, 0.2), (0.6, 0.8), (1.0, 0.3)), unit_distance=0.3)
cmap = prop5.GetRGBTransferFunction(0)
cmap.RemoveAllPoints()
for i in range(256):
    t = i / 255.0
    cmap.AddRGBPoint(t, 0.27 + 0.7 * t * t, 0.1 + 0.8 * np.sin(1.5 * t), 0.33 + 0.3 * np.cos(3 * t))
m5 = S.vtkPartialPreIntegrationMapper()
sc5 = S.Scene(grid, prop5, m5, size=(W, H))
sc5.default_view()
sc5.window.Render()
e = S.errors(sc5.float_image(), sc5.exact())
cells, pieces = m5.GetNumberOfCellsRendered(), m5.GetNumberOfPiecesRendered()
check(e["max"] <= 1 / 255.0 and pieces < 3 * cells,
      "256-node smooth colour map: max error %.2g, %d pieces for %d cells" % (e["max"], pieces, cells))
sys.exit(checks.finish())
