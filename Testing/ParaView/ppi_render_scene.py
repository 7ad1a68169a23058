"""pvpython / pvbatch (also `mpiexec -np N pvbatch --symmetric`): renders the
default scene with the "Partial Pre-Integration" representation (or, with
REPRESENTATION "Volume", the stock one on the same transfer function) to
OUT.png and prints, per rank, how many cells the rank's mapper drew (-1 for
the stock representation) and whether its volume property has dependent
components (-1 where the representation is on a server). With HOST:PORT it
connects to that pvserver first and loads the plugin on both sides; the
server renders (RemoteRenderThreshold 0). --separate-opacity: the scene with
Use Separate Opacity Array (ppi_paraview.wavelet_scene). --translucent-slice:
also a Slice of the mesh (normal (1, 1, 0), coloured by RTData, opacity 0.5),
which the view's depth peeling for volumes orders with the volume.
Usage: ppi_render_scene.py [--separate-opacity] [--translucent-slice] PLUGIN.so OUT.png [N [REPRESENTATION [HOST:PORT]]]"""
import os
import sys

from paraview import servermanager, simple
from paraview.simple import Connect, LoadPlugin

import ppi_paraview as P

separate_opacity = "--separate-opacity" in sys.argv
translucent_slice = "--translucent-slice" in sys.argv
args = [a for a in sys.argv[1:] if not a.startswith("--")]
plugin, out = args[0:2]
n = int(args[2]) if len(args) > 2 else 21
representation = args[3] if len(args) > 3 else P.REPRESENTATION
server = args[4] if len(args) > 4 else None
if server:
    host, port = server.rsplit(":", 1)
    Connect(host, int(port))
    LoadPlugin(plugin, remote=False, ns=globals())
    LoadPlugin(plugin, remote=True, ns=globals())
else:
    P.load_plugin(plugin, globals())
messages = P.Messages()
v, source, display = P.wavelet_scene(n, representation=representation,
                                     separate_opacity=separate_opacity)
if translucent_slice:
    cut = simple.Slice(Input=source)
    cut.SliceType.Normal = [1, 1, 0]
    shown = simple.Show(cut, v)
    simple.ColorBy(shown, ("POINTS", "RTData"))
    shown.Opacity = 0.5
    P.set_camera(v)
if server:
    v.RemoteRenderThreshold = 0
    if os.environ.get("PPI_COMPRESSOR"):  # e.g. "NULL": images delivered uncompressed
        v.CompressorConfig = os.environ["PPI_COMPRESSOR"]
P.Render(v)
P.SaveScreenshot(out, v, ImageResolution=list(v.ViewSize), TransparentBackground=0)
pm = servermanager.vtkProcessModule.GetProcessModule()
errors = messages.take()
cells = P.mapper(display).GetNumberOfCellsRendered() \
    if representation == P.REPRESENTATION and not server else -1
dependent = -1 if server else \
    int(not display.GetClientSideObject().GetActiveRepresentation().GetActor().GetProperty()
        .GetIndependentComponents())
print("rank %d of %d: cells %d errors %d dependent %d" % (
    pm.GetPartitionId(), pm.GetNumberOfLocalPartitions(), cells, len(errors), dependent), flush=True)
# pvbatch: end the script normally (sys.exit() skips MPI_Finalize); an
# exception makes pvbatch exit with an error.
if errors:
    raise RuntimeError("VTK errors: %s" % errors)
