"""Cut cells as pieces or as one fragment loop: for each scene, the frame time
(median of 5 frames, camera nudged, the three settings alternated twice in one
run), the pieces drawn and the float error against the exact reference, with
the mapper's MaximumPiecesPerCell at 1e9 (always pieces: one per interval
between the nodes that cut a cell), 0 (never: each cell once, the fragment
shader integrating the parts between the nodes its segment crosses) and the
default (pieces while at most 2.5 per cell). Scenes: the benchmark's colour-map
series (wavelet, 1024x768) and its scenes with the real datasets (512x512).
Usage (after . build/env.sh):
  PYTHONPATH=Testing/Python:$PYTHONPATH xvfb-run -a /usr/bin/python3 Benchmarks/bench_split.py [--data DIR] [--only TEXT]"""
import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench as B  # noqa: E402
import ppi_scenes as S  # noqa: E402

SETTINGS = [("pieces", 1e9), ("loop", 0.0), ("default", None)]


def median_frame(sc, frames=5):
    times = []
    for k in range(frames):
        sc.camera.Azimuth(1e-3 if k % 2 else -1e-3)
        start = time.perf_counter()
        sc.window.Render()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def measure(label, grid, prop, size, view=None):
    mapper = S.vtkPartialPreIntegrationMapper()
    default = mapper.GetMaximumPiecesPerCell()
    sc = S.Scene(grid, prop, mapper, size=size)
    sc.default_view(*(view or ()))
    sc.window.Render()
    times = {name: [] for name, _ in SETTINGS}
    for _ in range(2):
        for name, value in SETTINGS:
            mapper.SetMaximumPiecesPerCell(default if value is None else value)
            sc.window.Render()
            times[name].append(median_frame(sc))
    exact = S.exact_image(sc, prop)  # the camera as the timing left it
    row = {"scene": label, "cells": grid.GetNumberOfCells()}
    for name, value in SETTINGS:
        mapper.SetMaximumPiecesPerCell(default if value is None else value)
        sc.window.Render()
        row[name] = {"median_frame_s": float(np.median(times[name])),
                     "pieces": int(mapper.GetNumberOfPiecesRendered()),
                     "split": bool(mapper.GetLastRenderSplit()),
                     "float_max": float(np.abs(sc.float_image() - exact).max())}
    p, l, d = row["pieces"], row["loop"], row["default"]
    print("| %s | %d | %.3f s, %d pieces, %.1e | %.3f s, %.1e | %.2f | %s, %.2f |" % (
        label, row["cells"], p["median_frame_s"], p["pieces"], p["float_max"], l["median_frame_s"],
        l["float_max"], l["median_frame_s"] / p["median_frame_s"], "pieces" if d["split"] else "loop",
        d["median_frame_s"] / p["median_frame_s"]), flush=True)
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=B.DEFAULT_DATA)
    ap.add_argument("--only", default="")
    args = ap.parse_args()
    print("| scene | cells | pieces: frame, pieces, float max | loop: frame, float max | loop / pieces | default: choice, / pieces |")
    print("|---|---|---|---|---|---|")
    grid = S.wavelet(26)
    for label, nodes, space, scale in B.colormap_maps(False):
        if args.only not in label:
            continue
        prop = S.wavelet_colour_map(nodes, space, scale)
        measure("wavelet, %s (%d nodes)" % (label, len(nodes)), grid, prop, (1024, 768))
    for name, build, make_prop, view, size, _ in B.scenes(args.data, False):
        if args.only not in name or name.startswith("tet_"):
            continue
        measure(name, build(), make_prop(), (size, size), view)


if __name__ == "__main__":
    main()
