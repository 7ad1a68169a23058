"""A user's first session with the plugin, in the ParaView GUI: `paraview
--test-script=journey.xml --exit` plays back what a user does with the mouse
(menus, the Representation toolbar, the Color Map Editor and its preset dialog,
the rescale dialog, the Properties panel, the Coloring toolbar, the VCR
controls, Save State / Load State) and, after each step, runs that step's
checks in the GUI's Python shell (ppi_journey.py: screenshot, the volume
against the exact reference, the screenshot against that volume over the view
without it). The steps:
   1 File > Open Blunt Fin (PLOT3D Reader; its Q file in the Properties panel), Apply
   2 Representation toolbar: "Partial Pre-Integration" (an array is picked)
   3 Color Map Editor: preset "Viridis (matplotlib)"
   4 Rescale to Custom Range 0.5 .. 3
   5 Properties panel: Scalar Opacity Unit Distance 0.3
   6 Coloring toolbar: Momentum, Magnitude
   7 the view's Depth Peeling for Volumes off (ppi_journey says why), Filters > Slice,
     Apply: an opaque slice through the volume
   8-10 File > Open a time series (Blunt Fin with a bump in Density that moves
        with time, written by this script into TEMPDIR), Apply, switched to the
        representation in the Properties panel; First Frame, Next Frame x2,
        Play (to the end): frames at times 0, 2, 4
  11-12 File > Save State, Edit > Reset Session, File > Load State: the same picture
What a user does with the mouse and the Python shell does instead: the camera
(set once, after step 1), Depth Peeling for Volumes off (step 7), unticking the
slice's Show Plane (step 7), hiding Blunt Fin's volume (its eye, step 8).
The screenshots stay in TEMPDIR/TestParaViewJourney/, with strip.png (five of
them at half size); --docs DIR also writes that strip to DIR/paraview-journey.png
(--strip-only: from the screenshots of the last run, without running the GUI).
Usage: /usr/bin/python3 TestParaViewJourney.py DATA_DIR TEMPDIR [--docs DIR] [--strip-only]
Runs on the caller's X display (ctest under xvfb-run)."""
import os
import subprocess
import sys
from xml.sax.saxutils import quoteattr

import numpy as np
import ppi_scenes as S
from vtkmodules.util.numpy_support import numpy_to_vtk
from ppi_check import Checks

here = os.path.dirname(os.path.abspath(__file__))
data, temp = sys.argv[1:3]
docs = sys.argv[sys.argv.index("--docs") + 1] if "--docs" in sys.argv else None
outdir = os.path.join(temp, "TestParaViewJourney")
os.makedirs(outdir, exist_ok=True)
state_file = os.path.join(outdir, "journey.pvsm")
series_dir = os.path.join(outdir, "series")
TIMES = 5


def write_strip():
    """Five of the screenshots, at half size, side by side: strip.png (and the docs' copy)."""
    images = []
    for name in ("02-representation", "03-preset", "06-magnitude", "07-slice", "09-frame-t2"):
        reader = S.vtk.vtkPNGReader()
        reader.SetFileName(os.path.join(outdir, name + ".png"))
        reader.Update()
        image = reader.GetOutput()
        w, h, _ = image.GetDimensions()
        images.append(S.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[::2, ::2, :3])
    gap = np.full((images[0].shape[0], 4, 3), 255, np.uint8)
    strip = np.concatenate(sum(([image, gap] for image in images), [])[:-1], axis=1)
    for path in [os.path.join(outdir, "strip.png")] + (
            [os.path.join(docs, "paraview-journey.png")] if docs else []):
        S.write_png(strip, path)
        print("wrote %s" % path)


if "--strip-only" in sys.argv:
    write_strip()
    sys.exit(0)


def write_series():
    """pulse_<t>.vts, t = 0..4: Blunt Fin's grid and Momentum, its Density times a
    bump 1 + 1.5 exp(-((x - (4t - 4)) / 2)^2) that moves along the fin with t."""
    os.makedirs(series_dir, exist_ok=True)
    reader = S.vtk.vtkMultiBlockPLOT3DReader()
    reader.SetFileName(os.path.join(data, "bluntfinxyz.bin"))
    reader.SetQFileName(os.path.join(data, "bluntfinq.bin"))
    reader.AutoDetectFormatOn()
    reader.Update()
    grid = reader.GetOutput().GetBlock(0)
    x = S.vtk_to_numpy(grid.GetPoints().GetData())[:, 0]
    density = S.vtk_to_numpy(grid.GetPointData().GetArray("Density"))
    for t in range(TIMES):
        out = S.vtk.vtkStructuredGrid()
        out.SetDimensions(grid.GetDimensions())
        out.SetPoints(grid.GetPoints())
        bumped = numpy_to_vtk(density * (1.0 + 1.5 * np.exp(-((x - (4.0 * t - 4.0)) / 2.0) ** 2)),
                                deep=True)
        bumped.SetName("Density")
        out.GetPointData().AddArray(bumped)
        out.GetPointData().AddArray(grid.GetPointData().GetArray("Momentum"))
        writer = S.vtk.vtkXMLStructuredGridWriter()
        writer.SetFileName(os.path.join(series_dir, "pulse_%d.vts" % t))
        writer.SetInputData(out)
        writer.Write()

WINDOW = "pqClientMainWindow"
SHELL = WINDOW + "/pythonShellDock/pythonShell/consoleWidget"
PANEL = WINDOW + "/propertiesDock/propertiesPanel"
DISPLAY = PANEL + "/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel"
EDITOR = WINDOW + "/colorMapEditorDock/colorMapEditorPanel"
EDITOR_PROPERTIES = (EDITOR + "/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/"
                     "PropertiesFrame/Properties")
PRESETS = WINDOW + "/pqPresetDialog"
VCR = WINDOW + "/VCRToolbar"


def event(obj, command, arguments=""):
    return "  <pqevent object=%s command=%s arguments=%s />" % (
        quoteattr(obj), quoteattr(command), quoteattr(arguments))


def check(obj, prop, value):
    return "  <pqcheck object=%s property=%s arguments=%s />" % (
        quoteattr(obj), quoteattr(prop), quoteattr(value))


def python(call):
    """Runs a step of ppi_journey in the GUI's Python shell."""
    return event(SHELL, "executeCommand", "import ppi_journey as J; J.step(%s)" % call)


def menu(name, action):
    return [event(WINDOW + "/menubar", "activate", name),
            event(WINDOW + "/menubar/" + name, "activate", action)]


APPLY = event(PANEL + "/Accept", "activate")
PROPERTIES = PANEL + "/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel"
EVENTS = (
    menu("menu_View", "Python Shell") + [python("'setup'")] +
    # 1: open Blunt Fin
    menu("menu_File", "actionFileOpen") + [
        event(WINDOW + "/FileOpenDialog", "filesSelected", os.path.join(data, "bluntfinxyz.bin")),
        event("pqSelectReaderDialog/listWidget", "currentChangedbyItemName", "PLOT3D Reader"),
        event("pqSelectReaderDialog/okButton", "activate"),
        event(PROPERTIES + "/QFileName/FileChooser/FileButton", "activate"),
        event(PROPERTIES + "/QFileName/FileChooser/pqFileDialog", "filesSelected",
              os.path.join(data, "bluntfinq.bin")),
        APPLY, python("'opened'"),
        # 2: the Representation toolbar
        event(WINDOW + "/representationToolbar/displayRepresentation/comboBox", "activated",
              "Partial Pre-Integration"),
        event(WINDOW + "/variableToolbar/actionEditColorMap", "activate"),
        check(EDITOR + "/ArrayLabel", "text", "Array Name: Density"),
        python("'representation'"),
        # 3: a preset in the Color Map Editor
        event(EDITOR_PROPERTIES + "/ColorOpacityEditor/ChoosePreset", "activate"),
        event(PRESETS + "/widget/searchBox/SearchLineEdit", "set_string", "Viridis (matplotlib)"),
        event(PRESETS + "/gradients", "mousePress", "1,1,0,50,8,/0:0"),
        event(PRESETS + "/gradients", "mouseRelease", "1,0,0,50,8,/0:0"),
        event(PRESETS + "/apply", "activate"),
        event(PRESETS + "/close", "activate"),
        python("'preset'"),
        # 4: rescale to a custom range
        event(WINDOW + "/variableToolbar/actionRescaleCustomRange", "activate"),
        event("pqRescaleRangeDialog/MinimumScalar", "set_string", "0.5"),
        event("pqRescaleRangeDialog/MaximumScalar", "set_string", "3"),
        event("pqRescaleRangeDialog/RescaleButton", "activate"),
        python("'rescaled'"),
        # 5: the unit distance in the Properties panel (the representation's group)
        event(DISPLAY + "/PPIScalarOpacityUnitDistance/DoubleRangeWidget/DoubleLineEdit",
              "set_string", "1.5"),
        python("'unit_distance'"),
        # 6: colour by Momentum's magnitude
        event(WINDOW + "/variableToolbar/displayColor/Variables", "activated", "Momentum"),
        event(WINDOW + "/variableToolbar/displayColor/Components", "activated", "Magnitude"),
        check(EDITOR + "/ArrayLabel", "text", "Array Name: Momentum"),
        python("'magnitude'"),
        # 7: a slice through the volume (Depth Peeling for Volumes off first: see ppi_journey)
        python("'depth_peeling_for_volumes_off'"),
        event(WINDOW + "/menubar", "activate", "menuFilters"),
        event(WINDOW + "/menubar/menuFilters/Alphabetical", "activate", "Cut"),
        APPLY, python("'sliced'"),
        # 8-10: a time series, switched in the Properties panel; the animation
    ] + menu("menu_File", "actionFileOpen") + [
        event(WINDOW + "/FileOpenDialog", "filesSelected", os.path.join(series_dir, "pulse_..vts")),
        APPLY,
        event(DISPLAY + "/Representation/displayRepresentationWidget/comboBox", "activated",
              "Partial Pre-Integration"),
        python("'animation_ready'"),
        event(VCR + "/actionVCRFirstFrame", "activate"), python("'frame', '08-frame-t0', 0.0"),
        event(VCR + "/actionVCRNextFrame", "activate"),
        event(VCR + "/actionVCRNextFrame", "activate"), python("'frame', '09-frame-t2', 2.0"),
        event(VCR + "/actionVCRPlay", "activate"), python("'frame', '10-frame-t4', 4.0"),
        # 11-12: save the state, load it
        python("'save'"),
    ] + menu("menu_File", "actionFileSaveServerState") + [
        event(WINDOW + "/FileSaveServerStateDialog", "filesSelected", state_file),
    ] + menu("menu_Edit", "actionDelete_All") +  # Edit > Reset Session
    menu("menu_File", "actionFileLoadServerState") + [
        event(WINDOW + "/FileLoadServerStateDialog", "filesSelected", state_file),
        event("LoadStateOptionsDialog/widget/OKButton", "activate"),
        python("'reloaded'"),
        python("'finish'"),
    ])

write_series()
script = os.path.join(outdir, "journey.xml")
with open(script, "w") as f:
    f.write('<?xml version="1.0" ?>\n<pqevents>\n%s\n</pqevents>\n' % "\n".join(EVENTS))
for name in os.listdir(outdir):
    if name.endswith(".png") or name in ("verdict.txt", "journey.pvsm", "paraview.log"):
        os.remove(os.path.join(outdir, name))

plugin_dir = os.path.dirname(os.environ["PPI_PLUGIN"])
# no user settings; DASHBOARD_TEST_FROM_CTEST: ParaView's own GUI tests' setting, which
# answers its "Are you sure?" prompts (Reset Session) with yes
env = dict(os.environ, PV_PLUGIN_PATH=plugin_dir, PPI_JOURNEY_DIR=outdir, PPI_DATA_DIR=data,
           HOME=os.path.join(outdir, "home"), DASHBOARD_TEST_FROM_CTEST="1")
command = [os.environ["PPI_PARAVIEW"], "--dr", "--test-script=" + script, "--exit",
           "-qwindowgeometry", "1280x1000+0+0"]
print(" ".join(command), flush=True)
gui = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
try:
    log, _ = gui.communicate(timeout=800)
except subprocess.TimeoutExpired:
    gui.kill()
    log, _ = gui.communicate()
with open(os.path.join(outdir, "paraview.log"), "w") as f:
    f.write(log)
verdict = open(os.path.join(outdir, "verdict.txt")).read() if os.path.exists(
    os.path.join(outdir, "verdict.txt")) else ""

checks = Checks()
for line in verdict.splitlines():
    if line.startswith("ok   ") or line.startswith("FAIL "):
        checks.check(line.startswith("ok"), "GUI: " + line[5:])
    elif line.strip() and line != "journey finished":
        print("  " + line)
checks.check("journey finished" in verdict, "the GUI ran every step")
gl_errors = log.count("OpenGL errors detected")
checks.check(gl_errors == 0, "no OpenGL error in the GUI's log (%d)" % gl_errors)
checks.check(gui.returncode == 0 and "Success =  true" in log,
             "paraview played the events back and exited with 0 (exit code %s)" % gui.returncode)
if checks.failures or gui.returncode != 0:
    print(log[-6000:])
    print("(the whole log: %s)" % os.path.join(outdir, "paraview.log"))

if "journey finished" in verdict:
    write_strip()
sys.exit(checks.finish())
