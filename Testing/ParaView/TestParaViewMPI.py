"""Two MPI ranks: `mpiexec -np 2 pvbatch --symmetric` renders the default scene
with the "Partial Pre-Integration" representation like serial pvbatch does.

Both ranks must draw part of the mesh (the cells add up to the whole), and the
2-rank image must match the serial one within the tolerance below. ParaView
composites the ranks' images (IceT, ordered back to front because the
representation asks the view for ordered compositing) in 8 bits per channel,
so each compositing step may round by one level; an image composited in the
wrong order, or missing a rank, is off by tens of levels.
Usage: /usr/bin/python3 TestParaViewMPI.py TEMPDIR   (environment: see CMakeLists.txt)"""
import os
import re
import subprocess
import sys

import numpy as np
import ppi_scenes as S
from ppi_check import Checks
from vtkmodules.util.numpy_support import vtk_to_numpy

MAX_LEVELS = 8           # largest difference of a channel, in 1/255
MEAN_LEVELS = 0.5        # mean absolute difference over all channels and pixels
SHARE_OVER_2 = 0.02      # share of pixels off by more than 2 levels
CELLS = 5 * 20 ** 3      # the default scene's tetrahedra

temp = sys.argv[1]
env = os.environ
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ppi_render_scene.py")
checks = Checks()
check = checks.check


def run(command, out):
    if os.path.exists(out):
        os.remove(out)
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=300)
    ranks = [int(c) for c in re.findall(r"rank \d+ of \d+: cells (\d+) errors 0", p.stdout)]
    check(p.returncode == 0 and os.path.exists(out),
          "%s exited with %d" % (" ".join(command[:6]), p.returncode))
    if p.returncode != 0:
        print(p.stdout[-4000:])
    return ranks


def load(path):
    reader = S.vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(int)


def difference(a, b):
    d = np.abs(a - b)
    return d.max(), d.mean(), (d.max(axis=2) > 2).mean()


def close(stats):
    return stats[0] <= MAX_LEVELS and stats[1] <= MEAN_LEVELS and stats[2] <= SHARE_OVER_2


serial_png = os.path.join(temp, "TestParaViewMPI-serial.png")
mpi_png = os.path.join(temp, "TestParaViewMPI-2ranks.png")
serial = run([env["PPI_PVBATCH"], script, env["PPI_PLUGIN"], serial_png], serial_png)
mpi = run([env["PPI_MPIEXEC"], "--allow-run-as-root", "--oversubscribe", "-np", "2",
           env["PPI_PVBATCH"], "--symmetric", script, env["PPI_PLUGIN"], mpi_png], mpi_png)
check(serial == [CELLS], "serial: cells drawn %s" % serial)
check(len(mpi) == 2 and min(mpi) > 0 and sum(mpi) == CELLS,
      "2 ranks: cells drawn per rank %s (sum %d of %d)" % (mpi, sum(mpi), CELLS))
if not checks.failures:
    a, b = load(serial_png), load(mpi_png)
    stats = difference(a, b)
    check(close(stats), "2 ranks vs serial: max %d levels, mean %.3f, %.2f%% of pixels off by > 2 "
          "(tolerance %d, %.2f, %.0f%%)" % (stats[0], stats[1], 100 * stats[2], MAX_LEVELS,
                                            MEAN_LEVELS, 100 * SHARE_OVER_2))
    reader = S.vtk.vtkPNGReader()
    reader.SetFileName(mpi_png)
    reader.Update()
    print("info: vtkImageDifference (threshold 0, no shift, no averaging) error %g"
          % S.compare_with_baseline(reader.GetOutput(), serial_png))
    flipped = difference(a, a[::-1])
    check(not close(flipped), "the tolerance rejects the flipped serial image (max %d, mean %.2f)"
          % (flipped[0], flipped[1]))
sys.exit(checks.finish())
