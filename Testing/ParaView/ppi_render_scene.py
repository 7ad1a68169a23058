"""pvpython / pvbatch (also `mpiexec -np N pvbatch --symmetric`): renders the
default scene with the "Partial Pre-Integration" representation to OUT.png and
prints, per rank, how many cells the rank's mapper drew.
Usage: ppi_render_scene.py PLUGIN.so OUT.png [N]   (N: wavelet points per axis)"""
import sys

from paraview import servermanager

import ppi_paraview as P

plugin, out = sys.argv[1:3]
n = int(sys.argv[3]) if len(sys.argv) > 3 else 21
P.load_plugin(plugin, globals())
messages = P.Messages()
v, source, display = P.wavelet_scene(n)
P.Render(v)
P.SaveScreenshot(out, v, ImageResolution=list(v.ViewSize), TransparentBackground=0)
pm = servermanager.vtkProcessModule.GetProcessModule()
errors = messages.take()
print("rank %d of %d: cells %d errors %d" % (pm.GetPartitionId(), pm.GetNumberOfLocalPartitions(),
                                             P.mapper(display).GetNumberOfCellsRendered(),
                                             len(errors)), flush=True)
# pvbatch: end the script normally (sys.exit() skips MPI_Finalize); an
# exception makes pvbatch exit with an error.
if errors:
    raise RuntimeError("VTK errors: %s" % errors)
