"""The CPU's share of a frame (issue 16, target 2): the tetrahedralized
wavelet refined to N points a side (60: 1.03M tetrahedra), the camera turning
2 degrees every frame (the order and the pieces are made anew each frame), a
small window (256x256) so the draw stays short; the mapper's frame profile
(ProfileFramesOn: each phase waits for the GPU), medians over the frames, and
the CPU phases (prepare + sort + pieces) per tetrahedron.

    . build/env.sh
    PYTHONPATH=Testing/Python:$PYTHONPATH xvfb-run -a /usr/bin/python3 Benchmarks/bench_cpu.py [N] [FRAMES]

Compare two builds in one run by alternating them (each build's env.sh)."""
import sys

import numpy as np

import ppi_scenes as S


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 60
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    grid = S.wavelet(n)
    prop = S.wavelet_property(unit_distance=20.0 / (n - 1))
    m = S.vtkPartialPreIntegrationMapper()
    sc = S.Scene(grid, prop, m, size=(256, 256))
    sc.volume.SetScale(20.0 / (n - 1))
    sc.default_view()
    sc.window.Render()
    m.ProfileFramesOn()
    profiles = []
    for _ in range(frames):
        sc.camera.Azimuth(2.0)
        sc.window.Render()
        profiles.append(m.GetLastFrameProfile())
    p = np.median(profiles, axis=0)
    t = grid.GetNumberOfCells()
    print("%d tets, %d pieces: prepare %.1f ms, sort %.1f ms, pieces %.1f ms, draw %.1f ms, composite %.1f ms;"
          " CPU (prepare + sort + pieces) %.0f ns per tetrahedron" % (
              t, m.GetNumberOfPiecesRendered(), *(1e3 * p), 1e9 * (p[0] + p[1] + p[2]) / t))


if __name__ == "__main__":
    main()
