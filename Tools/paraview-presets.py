"""pvpython: writes the colour-map presets ParaView ships (the built-in entries
of vtkSMTransferFunctionPresets, not the user's own) as one JSON list in the
format of ParaView's preset files, one preset per line. ppi-render embeds the
file at build time (Tools/CMakeLists.txt), so it needs no ParaView to run.
Usage: pvpython --dr paraview-presets.py OUT.json"""
import json
import os
import sys

from paraview import servermanager, simple  # noqa: F401 (simple: the builtin session)

presets = servermanager.vtkSMTransferFunctionPresets.GetInstance()
entries = [json.loads(presets.GetPresetAsString(i)) for i in range(presets.GetNumberOfPresets())
           if presets.IsPresetBuiltin(i)]
if not entries:
    sys.exit("paraview-presets.py: ParaView reports no built-in presets")
out = sys.argv[1]
with open(out + ".tmp", "w") as f:
    f.write("[\n" + ",\n".join(json.dumps(e, sort_keys=True, separators=(",", ":"))
                               for e in entries) + "\n]\n")
os.replace(out + ".tmp", out)
print("%s: %d presets" % (out, len(entries)))
