"""What compositing the pixels of overlapping cells per pixel costs
(vtkPartialPreIntegrationMapper::PerPixelOverlaps, the default) against the
order alone, on the meshes with inverted cells of bench_orders.py: per view
the overlapping cells found, the fragments listed, the frame time (median of
5 renders, the camera nudged: each sorts again) with the lists and without,
and the float max error against the exact reference at entry ties (where no
order of whole cells matches it) and over the whole image; per mesh the
first frame with and without (the search for overlapping cells, once per
mesh, is in it). The GPU memory is GetGPUMemoryBytes (the lists included).

    . build/env.sh
    PYTHONPATH=Testing/Python:$PYTHONPATH xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \\
        /usr/bin/python3 Benchmarks/bench_overlaps.py [--size 256] [--only 'NAME;...']
"""
import argparse
import os
import sys
import time

import numpy as np
import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "Testing", "Python"))
import bench as B  # noqa: E402
import bench_orders as O  # noqa: E402
import ppi_scenes as S  # noqa: E402

MESHES = ["U inverted", "S inverted", "can.vtu, GlobalNodeId", "can.vtu, DISPL", "combustor", "spx"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--only", default="", help="mesh names, separated by ';'")
    ap.add_argument("--data", default=B.DEFAULT_DATA)
    args = ap.parse_args()
    only = [s for s in args.only.split(";") if s] or MESHES
    print("| mesh | view | overlapping cells | fragments listed | GPU MB (lists, order alone) | frame s (lists, order alone) "
          "| entry ties max x1024 (lists, order alone) | image max x1024 (lists, order alone) |")
    print("|---|---|---|---|---|---|---|---|")
    for name, build, make_prop, views in O.meshes(args.data):
        if name not in only:
            continue
        grid = build()
        prop = make_prop()
        first = {}
        for on in (False, True):  # a new mapper each: the first frame sets the mesh up
            m = S.vtkPartialPreIntegrationMapper()
            m.SetPerPixelOverlaps(on)
            sc = S.Scene(grid, prop, m, size=(args.size, args.size))
            sc.default_view(*views[0])
            t = time.perf_counter()
            sc.window.Render()
            first[on] = time.perf_counter() - t
        for az, el, dolly in views:
            sc.default_view(az, el, dolly)
            exact = sc.exact()
            overlap = S.overlap_pixels(grid, sc.camera, args.size, args.size, entry_ties=True)
            row = {}
            view = vtk.vtkCamera()
            view.DeepCopy(sc.camera)
            for on in (True, False):
                sc.camera.DeepCopy(view)  # the exact image's view (render_timed nudges it)
                m.SetPerPixelOverlaps(on)
                sc.window.Render()
                e = S.float_errors(sc.float_image(), exact, grid, sc.camera, overlap=overlap)
                row[on] = (sc.render_timed()[1], e["entry_tie_max"], max(e["max"], e["overlap_max"], e["entry_tie_max"]),
                           m.GetGPUMemoryBytes() / 1e6, m.GetLastRenderOverlappingCells(), m.GetLastRenderListFragments())
            print("| %s | (%g, %g) | %d | %d | %.1f, %.1f | %.3f, %.3f | %.2f, %.2f | %.2f, %.2f |" % (
                name, az, el, row[True][4], row[True][5], row[True][3], row[False][3], row[True][0], row[False][0],
                1024 * row[True][1], 1024 * row[False][1], 1024 * row[True][2], 1024 * row[False][2]), flush=True)
        print("| %s | first frame (mesh set-up) | | | | %.3f, %.3f | | |" % (name, first[True], first[False]), flush=True)


if __name__ == "__main__":
    main()
