"""pvpython: what ParaView does while the mouse moves, on a ~1M-tetrahedron grid
(issue 16, target 4): the wavelet on an N^3 grid, tetrahedralized (56: 831,875
tetrahedra), the "Partial Pre-Integration" representation, pvpython's default
view size (400x400) unless given; still and interactive frame times (the camera turning
2 degrees a frame, medians of 4; interactive frames through the view proxy, as
ParaView's interactor renders them, which makes the LOD data), with
ParaView's default LOD threshold (20 MB: interactive frames draw the LOD): the
representation's Volume LOD at its default (15000 cells) and at 50000, the
stock outline (Volume LOD off), and the LOD off (interactive frames draw the
whole volume at the mapper's interactive image sample distance).
Usage: pvpython bench_paraview_interactive.py PLUGIN.so [N] [WxH]"""
import statistics
import sys
import time

import ppi_paraview as P
from paraview import simple
P.load_plugin(sys.argv[1], globals())
n = int(sys.argv[2]) if len(sys.argv) > 2 else 56
src = simple.Tetrahedralize(Input=P.wavelet(n))
src.UpdatePipeline()
for lod in ("volume LOD", "volume LOD 50000", "outline", "off"):
    v = P.view([int(x) for x in (sys.argv[3] if len(sys.argv) > 3 else "400x400").split("x")])
    d = simple.Show(src, v)
    simple.ColorBy(d, ("POINTS", "RTData"))
    d.SetRepresentationType(P.REPRESENTATION)
    P.set_transfer_function("RTData")
    if lod == "off":
        v.LODThreshold = 1e9
    d.VolumeLOD = 0 if lod == "outline" else 1
    if lod == "volume LOD 50000":
        d.VolumeLODCells = 50000
    v.ResetCamera()
    simple.Render(v)
    view = v.GetClientSideObject()
    cam = view.GetActiveCamera()
    def timed(fn, k=4):
        t = []
        for i in range(k + 1):
            cam.Azimuth(2)
            s = time.perf_counter(); fn(); t.append(time.perf_counter() - s)
        return statistics.median(t[1:])
    still = timed(view.StillRender)
    inter = timed(v.InteractiveRender)
    m = P.mapper(d)
    print("%s: view %s, LODThreshold %s MB, cells %d: still %.2f s, interactive %.3f s (%.1f fps), LOD used %s" % (
        lod, list(v.ViewSize), v.LODThreshold, m.GetNumberOfCellsRendered(), still, inter, 1 / inter,
        view.GetUsedLODForLastRender()), flush=True)
    simple.Delete(d); simple.Delete(v)
