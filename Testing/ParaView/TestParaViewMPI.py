"""RANKS MPI ranks (default 2, oversubscribed if need be): `mpiexec -np RANKS
pvbatch --symmetric` renders the default scene with the "Partial
Pre-Integration" representation like serial pvbatch does. With --with-volume
the stock "Volume" representation is measured in the same run, on the same
transfer function, and its figures printed beside ours.

With --separate-opacity the scene has Use Separate Opacity Array on (colour by
RTData, opacity from a second point array: ppi_paraview.wavelet_scene), and
every rank's volume property must have dependent components.

With --translucent-slice the scene also has a translucent Slice through the
mesh, which the view's depth peeling for volumes orders with the volume on
every rank before IceT composites them (ppi_render_scene.py).

Every rank must draw part of the mesh (the cells add up to the whole), and the
parallel image must match the serial one within the tolerance below. ParaView
composites the ranks' images (IceT, ordered back to front because the
representation asks the view for ordered compositing) in 8 bits per channel,
so each compositing step may round by one level; an image composited in the
wrong order, or missing a rank, is off by tens of levels.
Usage: /usr/bin/python3 TestParaViewMPI.py TEMPDIR [RANKS] [--with-volume] [--separate-opacity]
       [--translucent-slice]
(environment: see CMakeLists.txt)"""
import os
import re
import subprocess
import sys

import numpy as np
import ppi_scenes as S
from ppi_check import Checks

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
    ranks = [(int(c), int(d)) for c, d in
             re.findall(r"rank \d+ of \d+: cells (-?\d+) errors 0 dependent (-?\d+)", p.stdout)]
    check(p.returncode == 0 and os.path.exists(out),
          "%s exited with %d" % (" ".join(command[:6]), p.returncode))
    if p.returncode != 0:
        print(p.stdout[-4000:])
    return ranks


def difference(a, b):
    d = np.abs(a - b)
    return d.max(), d.mean(), (d.max(axis=2) > 2).mean()


positional = [a for a in sys.argv[2:] if not a.startswith("--")]
ranks = int(positional[0]) if positional else 2
with_volume = "--with-volume" in sys.argv
separate = "--separate-opacity" in sys.argv
translucent = "--translucent-slice" in sys.argv
scene = (["--separate-opacity"] if separate else []) + (["--translucent-slice"] if translucent else [])


def render(representation, n_ranks):
    tag = representation.replace(" ", "") + ("-SeparateOpacity" if separate else "") + \
        ("-TranslucentSlice" if translucent else "")
    serial_png = os.path.join(temp, "TestParaViewMPI-%s-serial.png" % tag)
    mpi_png = os.path.join(temp, "TestParaViewMPI-%s-%dranks.png" % (tag, n_ranks))
    args = [script] + scene + [env["PPI_PLUGIN"], None, "21", representation]
    k = args.index(None)
    serial = run([env["PPI_PVBATCH"]] + args[:k] + [serial_png] + args[k + 1:], serial_png)
    mpi = run([env["PPI_MPIEXEC"], "--allow-run-as-root", "--oversubscribe", "-np", str(n_ranks),
               env["PPI_PVBATCH"], "--symmetric"] + args[:k] + [mpi_png] + args[k + 1:], mpi_png)
    if separate:
        check(serial and mpi and all(d == 1 for _, d in serial + mpi),
              "%s, Use Separate Opacity Array: dependent components on every rank (%s)"
              % (representation, [d for _, d in serial + mpi]))
    return [c for c, _ in serial], [c for c, _ in mpi], serial_png, mpi_png


# the stock representation first: with --separate-opacity its figures are the tolerance
vstats = None
if with_volume:
    vs, vm, vs_png, vm_png = render("Volume", ranks)
    check(len(vm) == ranks, "stock Volume: %d ranks rendered" % len(vm))
    if len(vm) == ranks:
        vstats = difference(S.png_rgb(vs_png), S.png_rgb(vm_png))
        print("info: stock Volume, %d ranks vs serial: max %d levels, mean %.3f, %.2f%% of pixels off "
              "by > 2" % (ranks, vstats[0], vstats[1], 100 * vstats[2]))
tolerance = (MAX_LEVELS, MEAN_LEVELS, SHARE_OVER_2)
if separate:
    # the silhouettes differ between serial and parallel by tens of levels
    # for both representations (docs/paraview.md): the stock's figures
    tolerance = tuple(max(t, v) for t, v in zip(tolerance, vstats)) if vstats else (-1, -1, -1)


def close(stats):
    return all(s <= t for s, t in zip(stats, tolerance))


serial, mpi, serial_png, mpi_png = render("Partial Pre-Integration", ranks)
check(serial == [CELLS], "serial: cells drawn %s" % serial)
check(len(mpi) == ranks and min(mpi, default=0) > 0 and sum(mpi) == CELLS,
      "%d ranks: cells drawn per rank %s (sum %d of %d)" % (ranks, mpi, sum(mpi), CELLS))
if not checks.failures:
    a, b = S.png_rgb(serial_png), S.png_rgb(mpi_png)
    stats = difference(a, b)
    check(close(stats), "%d ranks vs serial: max %d levels, mean %.3f, %.2f%% of pixels off by > 2 "
          "(tolerance %d, %.3f, %.2f%%%s)" % (ranks, stats[0], stats[1], 100 * stats[2], tolerance[0],
                                              tolerance[1], 100 * tolerance[2],
                                              ", the stock's" if separate else ""))
    reader = S.vtk.vtkPNGReader()
    reader.SetFileName(mpi_png)
    reader.Update()
    print("info: vtkImageDifference (threshold 0, no shift, no averaging) error %g"
          % S.compare_with_baseline(reader.GetOutput(), serial_png))
    flipped = difference(a, a[::-1])
    check(not close(flipped), "the tolerance rejects the flipped serial image (max %d, mean %.2f)"
          % (flipped[0], flipped[1]))
sys.exit(checks.finish())
