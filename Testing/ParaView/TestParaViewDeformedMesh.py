"""pvpython: a deformed mesh as a ParaView user opens it: ../shared/data's
can.vtu (a crushed can, 339 of its 28800 tetrahedra inverted, walls pushed
through each other) read with ParaView's reader, the "Partial Pre-Integration"
representation, coloured by DISPL (a vector: its Magnitude, as ParaView's
Coloring picks it) through ParaView's default colour map and opacity ramp over
the range. The representation's "Per-Pixel Overlaps" is on by default, the
mapper finds the overlapping cells and lists their pixels' fragments, and its
float image is within 1/1024 of the exact reference at every pixel both cover
(measured 0.10-0.29/1024; the order alone 0.74-2.87/1024); with the property off, the lists go
and the image is the order's. Three views. No VTK error is printed.
Usage: pvpython TestParaViewDeformedMesh.py PLUGIN.so DATA_DIR TEMPDIR"""
import os
import sys

import numpy as np
from paraview import simple

import ppi_paraview as P
from ppi_check import Checks

plugin, data, temp = sys.argv[1:4]
messages = P.Messages()
P.load_plugin(plugin, globals())
checks = Checks()
check = checks.check

v = P.view([240, 240])
reader = simple.XMLUnstructuredGridReader(FileName=[os.path.join(data, "can.vtu")])
display = simple.Show(reader, v)
display.SetRepresentationType(P.REPRESENTATION)
simple.ColorBy(display, ("POINTS", "DISPL", "Magnitude"))
display.RescaleTransferFunctionToDataRange(True, False)
check(display.PerPixelOverlaps == 1, "Per-Pixel Overlaps is on by default")
v.ResetCamera()
camera = v.GetActiveCamera()
for k, (azimuth, elevation) in enumerate([(30, 20), (120, -10), (250, 60)]):
    v.ResetCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    display.PerPixelOverlaps = 1
    P.screenshot(v, os.path.join(temp, "TestParaViewDeformedMesh-%d.png" % k))
    m = P.mapper(display)
    image, exact = P.volume_image(display, v), P.exact_image(display, v)
    both = (image[..., 3] > 0) & (exact[..., 3] > 0)
    error = float(np.abs(image - exact).max(axis=2)[both].max(initial=0))
    view = "view (%d, %d): " % (azimuth, elevation)
    check(m.GetLastRenderOverlappingCells() > 0 and m.GetLastRenderListFragments() > 0 and
          m.GetLastRenderListOverflow() == 0,
          view + "%d overlapping cells, %d fragments listed, %d left out" % (
              m.GetLastRenderOverlappingCells(), m.GetLastRenderListFragments(),
              m.GetLastRenderListOverflow()))
    check(error <= 1 / 1024.0 and both.sum() > 1000,
          view + "per pixel: max %.3g/1024 over %d pixels both cover" % (1024 * error, both.sum()))
    display.PerPixelOverlaps = 0
    simple.Render(v)
    order = P.volume_image(display, v)
    order_error = float(np.abs(order - exact).max(axis=2)[both].max(initial=0))
    check(m.GetLastRenderListFragments() == 0 and order_error > error,
          view + "Per-Pixel Overlaps off: no lists, the order alone %.3g/1024" % (1024 * order_error))
errors = messages.take()
check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:3]))
P.finish(checks)
