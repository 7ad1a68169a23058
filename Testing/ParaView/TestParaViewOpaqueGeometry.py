"""pvpython: opaque geometry in front of the volume hides it. An opaque sphere
between the camera and the wavelet volume must look as it does alone, with the
stock "Volume" representation (checked first: the test is sound) and with
"Partial Pre-Integration".

The mapper cuts each segment at the opaque depth it reads from the
framebuffer, so the sphere hides what lies behind it.
Usage: pvpython TestParaViewOpaqueGeometry.py PLUGIN.so TEMPDIR"""
import os
import sys

import numpy as np
import ppi_paraview as P
from ppi_check import Checks
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, temp = sys.argv[1:3]
checks = Checks()
check = checks.check
P.load_plugin(plugin, globals())
# on the camera's line of sight, 30 from the centre: wholly in front of the volume
SPHERE = {"Center": [14.1, 10.3, 24.4], "Radius": 4.0, "ThetaResolution": 32, "PhiResolution": 32}


def render(representation):
    v = P.view()
    if representation:
        display = simple.Show(simple.Tetrahedralize(Input=P.wavelet()), v)
        simple.ColorBy(display, ("POINTS", "RTData"))
        display.SetRepresentationType(representation)
        P.set_transfer_function(display=display)
    sphere = simple.Show(simple.Sphere(**SPHERE), v)
    sphere.DiffuseColor = [1.0, 1.0, 1.0]
    P.set_camera(v)
    name = (representation or "sphere").replace(" ", "_")
    image = P.screenshot(v, os.path.join(temp, "TestParaViewOpaqueGeometry-%s.png" % name))
    return vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int)


alone = render(None)
covered = (alone.max(axis=1) > 0).reshape(P.IMAGE_SIZE[1], P.IMAGE_SIZE[0])
disc = covered.copy()
for _ in range(2):  # not the silhouette's pixels, which the sphere covers in part
    disc[1:-1, 1:-1] &= disc[:-2, 1:-1] & disc[2:, 1:-1] & disc[1:-1, :-2] & disc[1:-1, 2:]
disc = disc.ravel()
covered = covered.ravel()
check(disc.mean() > 0.05, "the sphere covers %.0f%% of the image" % (100 * disc.mean()))
for representation in ("Volume", P.REPRESENTATION):
    image = render(representation)
    inside = np.abs(image[disc] - alone[disc]).max()
    outside = (image[~covered].max(axis=1) > 10).mean()
    check(outside > 0.05, "%s: the volume shows around the sphere (%.0f%% of the rest)"
          % (representation, 100 * outside))
    check(inside <= 2, "%s: the sphere's pixels are the sphere's (largest difference %d/255)"
          % (representation, inside))
P.finish(checks)
