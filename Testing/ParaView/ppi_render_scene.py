"""pvpython / pvbatch (also `mpiexec -np N pvbatch --symmetric`): renders the
default scene with the "Partial Pre-Integration" representation (or, with
REPRESENTATION "Volume", the stock one on the same transfer function) to
OUT.png and prints, per rank, how many cells the rank's mapper drew (-1 for
the stock representation). With HOST:PORT it connects to that pvserver first
and loads the plugin on both sides; the server renders (RemoteRenderThreshold 0).
Usage: ppi_render_scene.py PLUGIN.so OUT.png [N [REPRESENTATION [HOST:PORT]]]"""
import os
import sys

from paraview import servermanager
from paraview.simple import Connect, LoadPlugin

import ppi_paraview as P

plugin, out = sys.argv[1:3]
n = int(sys.argv[3]) if len(sys.argv) > 3 else 21
representation = sys.argv[4] if len(sys.argv) > 4 else P.REPRESENTATION
server = sys.argv[5] if len(sys.argv) > 5 else None
if server:
    host, port = server.rsplit(":", 1)
    Connect(host, int(port))
    LoadPlugin(plugin, remote=False, ns=globals())
    LoadPlugin(plugin, remote=True, ns=globals())
else:
    P.load_plugin(plugin, globals())
messages = P.Messages()
v, source, display = P.wavelet_scene(n, representation=representation)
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
print("rank %d of %d: cells %d errors %d" % (pm.GetPartitionId(), pm.GetNumberOfLocalPartitions(),
                                             cells, len(errors)), flush=True)
# pvbatch: end the script normally (sys.exit() skips MPI_Finalize); an
# exception makes pvbatch exit with an error.
if errors:
    raise RuntimeError("VTK errors: %s" % errors)
