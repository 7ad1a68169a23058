"""make demo: renders the built-in default scene (VTK's wavelet, 40k
tetrahedra, no download) with each integration mode and VTK's own projected
tetrahedra mapper, writes PNGs and prints each one's error against the exact
integral and its frame time.  Usage: demo.py OUTDIR"""
import os
import sys

import numpy as np
import vtk

import ppi_scenes as S

out = sys.argv[1] if len(sys.argv) > 1 else "build/demo"
os.makedirs(out, exist_ok=True)
grid, prop = S.wavelet(), S.wavelet_property()
print("default scene: wavelet, %d tetrahedra, 300x300, llvmpipe" % grid.GetNumberOfCells())

ours = S.vtkPartialPreIntegrationMapper()
scene = S.Scene(grid, prop, ours)
scene.default_view()
exact = scene.exact()
S.write_png(exact[..., :3], os.path.join(out, "exact.png"))

rows = []
for name, setup in [("partial pre-integration", lambda m: m.SetIntegrationModeToPartialPreIntegration()),
                    ("average", lambda m: m.SetIntegrationModeToAverage())]:
    setup(ours)
    first, median = scene.render_timed()
    scene.default_view()
    scene.window.Render()
    img = scene.float_image()
    rgb, _ = scene.rgb()
    fname = name.replace(" ", "_").replace("-", "_") + ".png"
    S.write_png(rgb, os.path.join(out, fname))
    rows.append((name, first, median, S.errors(img, exact), S.errors(S.window_rgba(rgb), exact[..., :3])))

theirs = S.Scene(grid, prop, vtk.vtkOpenGLProjectedTetrahedraMapper())
theirs.default_view()
first, median = theirs.render_timed()
theirs.default_view()
theirs.window.Render()
rgb, _ = theirs.rgb()
S.write_png(rgb, os.path.join(out, "vtk_projected_tetrahedra.png"))
rows.append(("VTK projected tetrahedra", first, median, None, S.errors(S.window_rgba(rgb), exact[..., :3])))

print("%-26s %9s %9s %10s %10s %10s %9s" % ("renderer", "first s", "median s", "float max",
                                             "8-bit max", "8-bit rms", ">1/255"))
for name, first, median, fe, be in rows:
    print("%-26s %9.3f %9.3f %10s %10.4f %10.5f %8.1f%%" % (
        name, first, median, "%.4f" % fe["max"] if fe else "-", be["max"], be["rms"], 100 * be["over_1_255"]))
print("images in %s: exact.png, partial_pre_integration.png, average.png, vtk_projected_tetrahedra.png" % out)
