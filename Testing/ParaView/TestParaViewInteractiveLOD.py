"""pvpython: interactive frames of a mesh above the view's LOD threshold draw a
coarse volume (the representation's Volume LOD: the mesh resampled on about
Volume LOD Cells tetrahedra), not ParaView's outline, and still frames are
unchanged. The default scene (40k tetrahedra) with the view's LOD Threshold at
0 so that every interactive frame uses the LOD; interactive frames through
the view proxy, as ParaView's interactor renders them.
- Volume LOD on: the LOD frame covers about the still frame's pixels (at
  least 90% of them) and looks like it (mean difference under MEAN_ON levels),
  and the still frame after interaction is the still frame before, pixel for
  pixel.
- Volume LOD off: the LOD frame is ParaView's own LOD, a translucent surface
  of the mesh, far from the still frame: the check above can fail.
- No error or warning.
Usage: pvpython TestParaViewInteractiveLOD.py PLUGIN.so TEMPDIR"""
import os
import sys

import numpy as np
from paraview import simple
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
from vtkmodules.util.numpy_support import vtk_to_numpy

import ppi_paraview as P
from ppi_check import Checks

P.load_plugin(sys.argv[1], globals())
temp = sys.argv[2]
checks = Checks()
check = checks.check
messages = P.Messages()


def grab(v):
    """The view's last frame as it is (no render again), RGB."""
    g = vtkWindowToImageFilter()
    g.SetInput(v.GetRenderWindow())
    g.ShouldRerenderOff()
    g.ReadFrontBufferOff()
    g.Update()
    img = g.GetOutput()
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[..., :3].astype(int)


# measured: the 5000-cell volume 13.7 levels from the still frame, ParaView's LOD surface 94.7
MEAN_ON, MEAN_OFF = 20, 40


def covered(rgb):
    return rgb.max(axis=2) > 8


for on in (1, 0):
    v, source, display = P.wavelet_scene()
    v.LODThreshold = 0.0
    display.VolumeLOD = on
    display.VolumeLODCells = 5000
    v.StillRender()
    still = grab(v)
    v.InteractiveRender()
    lod = grab(v)
    used = v.GetClientSideObject().GetUsedLODForLastRender()
    v.StillRender()
    after = grab(v)
    share = covered(lod).sum() / max(1, covered(still).sum())
    mean = np.abs(lod - still)[covered(still)].mean()
    label = "Volume LOD %s" % ("on" if on else "off")
    check(used, "%s: the interactive frame used the view's LOD" % label)
    if on:
        check(share >= 0.9 and mean < MEAN_ON,
              "%s: the LOD frame is a volume: %.0f%% of the still frame's pixels, mean difference "
              "%.1f levels (bound %g)" % (label, 100 * share, mean, MEAN_ON))
        check(np.array_equal(after, still) and covered(still).sum() > 0.2 * still.shape[0] * still.shape[1],
              "%s: the still frame after interaction equals the one before (largest difference %d)" % (
                  label, np.abs(after - still).max()))
    else:
        check(mean > MEAN_OFF, "%s: the LOD frame is ParaView's translucent surface: mean difference "
              "%.1f levels from the still frame (at least %g)" % (label, mean, MEAN_OFF))
    simple.Delete(display)
    simple.Delete(v)
errors = messages.take()
check(not errors and not messages.warnings, "no error or warning (%s)" % "; ".join(
    e.strip().splitlines()[-1] for e in errors + messages.warnings))
P.finish(checks)
