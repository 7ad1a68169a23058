"""Rays lying exactly in a face plane: an axis-aligned camera on a grid plane
(ParaView's default view of a tetrahedralized image, odd view size) puts the
middle row and column of pixels in planes shared by two cells. Each such ray
must count once, on the GPU and in the exact reference: both must agree there
within 1/255, and the middle column must be as smooth as any other."""
import sys

import numpy as np

import ppi_scenes as S
from ppi_check import Checks

size = 101
mid = size // 2
sc = S.Scene(S.wavelet(15), S.wavelet_property(), S.vtkPartialPreIntegrationMapper(), size=(size, size))
sc.renderer.ResetCamera()  # looks down -z from x = y = 0: grid planes x = 0 and y = 0 contain the eye
sc.window.Render()
img = sc.float_image()
exact = sc.exact()
d = np.abs(img - exact).max(axis=2)
checks = Checks()
for name, a in (("GPU", img), ("exact reference", exact)):
    line = max(np.abs(a[:, mid] - 0.5 * (a[:, mid - 1] + a[:, mid + 1])).max(),
               np.abs(a[mid, :] - 0.5 * (a[mid - 1, :] + a[mid + 1, :])).max())
    other = max(np.abs(a[:, mid + k] - 0.5 * (a[:, mid + k - 1] + a[:, mid + k + 1])).max() for k in (5, 11, 17))
    checks.check(line <= 2 * other + 1e-3,
                 "%s: middle row/column deviates %.4f from its neighbours, other columns %.4f" % (name, line, other))
checks.check(d[mid, :].max() <= 1 / 255.0 and d[:, mid].max() <= 1 / 255.0,
             "GPU vs exact on the middle row/column: %.5f (elsewhere %.5f)" % (max(d[mid, :].max(), d[:, mid].max()), d.max()))
sys.exit(checks.finish())
