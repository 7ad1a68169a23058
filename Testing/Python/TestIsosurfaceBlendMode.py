"""The blend mode vtkVolumeMapper::ISOSURFACE_BLEND draws the isosurfaces
alone (no volume between them), with IsosurfacesInVolume off: two surfaces of
a random Delaunay mesh, opacity 0.6 and from the scalar opacity function
(IsosurfaceOpacity < 0), within 1/1024 (float) of the exact reference drawing
the surfaces alone on every pixel both cover that is no tie
(ppi_scenes.float_errors);
only the pieces that carry a surface are drawn (fewer than the cells); rays
that meet no surface stay transparent; back to the composite blend mode the
image is the volume's again, bit for bit.
Usage: TestIsosurfaceBlendMode.py [TEMPDIR]"""
import os
import sys

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

temp = sys.argv[1] if len(sys.argv) > 1 else "."
W = H = 160
VALUES = [0.42, 0.66]
ISOSURFACE_BLEND = 5  # vtkVolumeMapper::ISOSURFACE_BLEND
checks = Checks()
check = checks.check
grid = S.random_mesh(n_points=800, seed=11)
prop = S.simple_property(((0.0, 0.2), (1.0, 0.9)), unit_distance=0.2)
S.set_isosurfaces(prop, VALUES)
mapper = S.vtkPartialPreIntegrationMapper()
sc = S.Scene(grid, prop, mapper, size=(W, H))
sc.default_view(azimuth=40, elevation=25, dolly=1.2)
sc.window.Render()
volume_only = sc.float_image()
reference = S.vtkPartialPreIntegrationReference()
reference.SetBlendMode(ISOSURFACE_BLEND)
mapper.SetBlendMode(ISOSURFACE_BLEND)
images = []
for opacity in (0.6, -1.0):
    mapper.SetIsosurfaceOpacity(opacity)
    reference.SetIsosurfaceOpacity(opacity)
    sc.window.Render()
    ours = sc.float_image()
    images.append(ours)
    out = vtk.vtkFloatArray()
    reference.Render(grid, prop, sc.camera, W, H, out)
    exact = S.vtk_to_numpy(out).reshape(H, W, 4).copy()
    e = S.float_errors(ours, exact, grid, sc.camera, values=VALUES)
    pieces, cells = mapper.GetNumberOfPiecesRendered(), mapper.GetNumberOfCellsRendered()
    check(mapper.GetLastRenderIsosurfaces() == 2 and e["max"] <= 1 / 1024.0
          and e["ties"] <= max(2, 0.01 * e["covered"]) and 0 < pieces < cells,
          "surfaces alone, opacity %s: float max %.2e (%d ties of %d px), %d pieces drawn for %d cells" % (
              opacity, e["max"], e["ties"], e["covered"], pieces, cells))
# the volume is gone: where no surface is met (alpha 0 in the reference), nothing
volume_covered = volume_only[..., 3] > 0
surface_covered = exact[..., 3] > 0
empty = volume_covered & ~surface_covered
check(empty.sum() > 100 and float(images[-1][empty].max()) == 0.0,
      "%d pixels inside the volume meet no surface: all transparent" % empty.sum())
mapper.SetBlendMode(0)
sc.window.Render()
check(np.array_equal(sc.float_image(), volume_only) and mapper.GetLastRenderIsosurfaces() == 0,
      "composite blend mode again (IsosurfacesInVolume off): the volume's image, bit for bit")
S.write_png(np.concatenate([exact[..., :3], images[-1][..., :3], volume_only[..., :3]], axis=1),
            os.path.join(temp, "TestIsosurfaceBlendMode.png"))
sys.exit(checks.finish())
