"""Rays lying exactly in a face plane: an axis-aligned camera on a grid plane
(ParaView's default view of a tetrahedralized image, odd view size) puts the
middle row and column of pixels in planes shared by two cells. Each such ray
must count once, on the GPU and in the exact reference: both must agree there
within 1/255, and the middle column must be as smooth as any other."""
import sys

import numpy as np

import ppi_scenes as S

size = 101
mid = size // 2
sc = S.Scene(S.wavelet(15), S.wavelet_property(), S.vtkPartialPreIntegrationMapper(), size=(size, size))
sc.renderer.ResetCamera()  # looks down -z from x = y = 0: grid planes x = 0 and y = 0 contain the eye
sc.window.Render()
img = sc.float_image()
exact = sc.exact()
d = np.abs(img - exact).max(axis=2)
failures = 0
for name, a in (("GPU", img), ("exact reference", exact)):
    line = max(np.abs(a[:, mid] - 0.5 * (a[:, mid - 1] + a[:, mid + 1])).max(),
               np.abs(a[mid, :] - 0.5 * (a[mid - 1, :] + a[mid + 1, :])).max())
    other = max(np.abs(a[:, mid + k] - 0.5 * (a[:, mid + k - 1] + a[:, mid + k + 1])).max() for k in (5, 11, 17))
    ok = line <= 2 * other + 1e-3
    failures += not ok
    print("%s %s: middle row/column deviates %.4f from its neighbours, other columns %.4f" % (
        "ok  " if ok else "FAIL", name, line, other))
ok = d[mid, :].max() <= 1 / 255.0 and d[:, mid].max() <= 1 / 255.0
failures += not ok
print("%s GPU vs exact on the middle row/column: %.5f (elsewhere %.5f)" % ("ok  " if ok else "FAIL", max(d[mid, :].max(), d[:, mid].max()), d.max()))
print("%d passed, %d failed" % (3 - failures, failures))
sys.exit(1 if failures else 0)
