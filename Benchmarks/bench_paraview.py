"""pvpython: still and interactive (LOD) frame times of the "Partial Pre-Integration"
representation and of the stock "Volume" one (projected tetrahedra) on ~200k
tetrahedra: Blunt Fin through the PLOT3D reader (../shared/data) and a
generated wavelet. Not a ctest (it takes a minute); the README's numbers.
Usage: pvpython bench_paraview.py PLUGIN.so [DATA_DIR] [--size N] [--frames N]"""
import argparse
import os
import statistics
import time

import ppi_paraview as P
from paraview import simple

parser = argparse.ArgumentParser()
parser.add_argument("plugin")
parser.add_argument("data", nargs="?", default=os.environ.get("PPI_DATA_DIR", ""))
parser.add_argument("--size", type=int, default=512)
parser.add_argument("--frames", type=int, default=5)
args = parser.parse_args()
P.load_plugin(args.plugin, globals())


def bluntfin():
    xyz = os.path.join(args.data, "bluntfinxyz.bin")
    if not os.path.exists(xyz):
        return None
    reader = simple.PLOT3DReader(FileName=xyz, QFileName=[os.path.join(args.data, "bluntfinq.bin")])
    reader.BinaryFile = 1
    reader.MultiGrid = 0
    reader.HasByteCount = 0
    reader.IBlanking = 0
    return reader, ("POINTS", "Density"), [0.2, 0, 0.87, 0.01, 1.3, 0.15, 2.6, 0.6, 5.0, 1.0], 0.61


def wavelet():
    return simple.Tetrahedralize(Input=P.wavelet(35)), ("POINTS", "RTData"), None, 1.0


def timed(render, frames, camera):
    """(first frame, median of `frames` frames), the camera nudged before each."""
    times = []
    for k in range(frames + 1):
        camera.Azimuth(0.5 if k % 2 == 0 else -0.5)
        t = time.perf_counter()
        render()
        times.append(time.perf_counter() - t)
    return times[0], statistics.median(times[1:])


rows = []
for name, make in (("Blunt Fin (PLOT3D)", bluntfin), ("wavelet 35^3", wavelet)):
    made = make()
    if made is None:
        print("skipping %s: no data in %r" % (name, args.data))
        continue
    source, array, opacity, unit = made
    source.UpdatePipeline()
    # the stock Volume of a multiblock of structured grids fails in ParaView
    # 5.11 ("Can not execute simple algorithm vtkStructuredGridVolumeRepresentation"):
    # both representations get the merged (unstructured, hexahedral) grid
    if source.GetDataInformation().DataInformation.IsCompositeDataSet():
        source = simple.MergeBlocks(Input=source)
        source.UpdatePipeline()
    for rep in (P.REPRESENTATION, "Volume"):
        v = P.view([args.size, args.size])
        display = simple.Show(source, v)
        simple.ColorBy(display, array)
        display.SetRepresentationType(rep)
        if opacity:
            simple.GetOpacityTransferFunction(array[1]).Points = [
                x for i in range(0, len(opacity), 2) for x in (opacity[i], opacity[i + 1], 0.5, 0)]
        else:
            P.set_transfer_function(array[1])
        display.ScalarOpacityUnitDistance = unit
        v.ResetCamera()
        v.LODThreshold = 0.0  # interactive renders use the LOD geometry (default: above 20 MB)
        simple.Render(v)
        # Still frames: the view's own StillRender (vtkPVRenderView; the proxy's
        # skips frames whose properties did not change). Interactive frames:
        # the proxy's, as ParaView's interactor renders them: the view's own
        # InteractiveRender skips the LOD update and would time an empty LOD.
        view = v.GetClientSideObject()
        camera = view.GetActiveCamera()
        camera.Azimuth(30)
        camera.Elevation(20)
        camera.OrthogonalizeViewUp()
        still = timed(view.StillRender, args.frames, camera)
        interactive = timed(v.InteractiveRender, args.frames, camera)
        lod = view.GetUsedLODForLastRender()
        cells = ""
        if rep == P.REPRESENTATION:
            cells = P.mapper(display).GetNumberOfCellsRendered()
        rows.append((name, rep, cells, still, interactive, lod))
        print("%-20s %-24s tets %-7s still %.3f s (first %.3f)  interactive %.4f s (first %.3f)"
              "  LOD used: %s" % (name, rep, cells, still[1], still[0], interactive[1],
                                  interactive[0], lod), flush=True)
        simple.Delete(display)
        simple.Delete(v)
print("\n%d x %d, median of %d frames (first frame in brackets)" % (args.size, args.size,
                                                                     args.frames))
print("| data | representation | tetrahedra drawn | still frame | interactive (LOD) frame |")
print("|---|---|---|---|---|")
for name, rep, cells, still, interactive, lod in rows:
    print("| %s | %s | %s | %.3f s (%.3f) | %.4f s (%.3f)%s |" % (
        name, rep, cells or "", still[1], still[0], interactive[1], interactive[0],
        "" if lod else " (no LOD!)"))
P.Disconnect()
