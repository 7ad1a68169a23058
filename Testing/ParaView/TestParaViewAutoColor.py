"""pvpython: switching an uncoloured display to "Partial Pre-Integration" does what
switching it to "Volume" does: it colours the display by the first point array
(a cell array if there is none), sets up the colour map and the opacity function
on that array's range, and the first frame is the exact picture. The plugin does
this (vtkPartialPreIntegrationAutoColoring) because ParaView does it only for the
types it knows by name. One case per run (one ctest each,
TestParaViewAutoColor.<Case>):
  PointArray       display.SetRepresentationType(): the same array and the same
                   ranges as a "Volume" switch of an identical display; the first
                   frame equals the exact reference
  CellArray        only cell arrays: coloured by the cell array, as "Volume" is
  PropertySet      display.Representation = ... colours it too
  KeepsColouring   a display coloured by an array keeps that array and its map
  StateFile        a state saved after the switch loads (fresh pvpython) with the
                   array, the map and the same first frame
  StateAsSaved     a state saved with the representation and no array loads as
                   saved (uncoloured; one "No array" message), nothing is picked
                   while a state loads
Usage: pvpython TestParaViewAutoColor.py PLUGIN.so TEMPDIR CASE [--load]"""
import os
import subprocess
import sys

import ppi_paraview as P
from paraview import simple
from ppi_check import Checks
from ppi_paraview import S

plugin, temp, case = sys.argv[1:4]
load = "--load" in sys.argv
checks = Checks()
check = checks.check
P.load_plugin(plugin, globals())
messages = P.Messages()
# The exact reference of the first frame: the tests' usual bound for our
# float image against it (TestPythonImage, docs/bench/results.md: < 0.004).
EXACT_MAX = 2.0 / 255.0


def uncoloured(source, v):
    """`source` shown in `v` as ParaView shows new data, then with Solid Color."""
    display = simple.Show(source, v)
    simple.ColorBy(display, None)
    if display.ColorArrayName[1]:
        raise RuntimeError("ColorBy(None) left %s" % display.ColorArrayName)
    return display


def ranges(array):
    """The first and last node of the colour map and the opacity function of `array`."""
    rgb = simple.GetColorTransferFunction(array).RGBPoints
    pwf = simple.GetOpacityTransferFunction(array).Points
    return [rgb[0], rgb[-4]], [pwf[0], pwf[-4]]


def data_range(source, association, array):
    info = source.PointData if association == "POINTS" else source.CellData
    return list(info[array].GetRange())


def first_frame(display, v, name):
    """Renders once, checks that it drew, and returns the volume error against
    the exact reference."""
    P.set_camera(v)
    P.screenshot(v, os.path.join(temp, "TestParaViewAutoColor-%s.png" % name))
    cells = P.mapper(display).GetNumberOfCellsRendered()
    error = S.errors(P.volume_image(display, v), P.exact_image(display, v))
    check(cells > 0 and error["max"] <= EXACT_MAX,
          "%s: the first frame draws %d cells, max error %.4f against the exact reference"
          % (name, cells, error["max"]))
    return error


def like_volume(make_source, name):
    """Our switch and a "Volume" switch of identical displays pick the same array."""
    source = make_source()
    v = P.view()
    ours = uncoloured(source, v)
    ours.SetRepresentationType(P.REPRESENTATION)
    picked = list(ours.ColorArrayName)
    # the stock Volume, on its own display of the same data, in another view
    v2 = P.view()
    stock = uncoloured(source, v2)
    stock.SetRepresentationType("Volume")
    check(picked == list(stock.ColorArrayName) and picked[1] != "",
          "%s: coloured by %s, as a switch to Volume colours (%s)"
          % (name, picked, list(stock.ColorArrayName)))
    simple.Hide(source, v2)
    color, opacity = ranges(picked[1])
    expected = data_range(source, picked[0], picked[1])
    check(color == expected and opacity == expected,
          "%s: the colour map %s and the opacity function %s span the array's range %s"
          % (name, color, opacity, expected))
    return source, v, ours, picked


def point_array():
    source, v, display, picked = like_volume(lambda: simple.Tetrahedralize(Input=P.wavelet()),
                                             "point array")
    check(picked == ["POINTS", "RTData"], "the point array RTData is picked")
    first_frame(display, v, "PointArray")


def cell_array():
    def cells_only():
        # RTData as a cell array only (PassPointData off), plus no point array at all
        return simple.PointDatatoCellData(Input=simple.Tetrahedralize(Input=P.wavelet(11)),
                                          PassPointData=0)
    source, v, display, picked = like_volume(cells_only, "cell array")
    check(picked == ["CELLS", "RTData"], "the cell array RTData is picked (%s)" % picked)
    first_frame(display, v, "CellArray")


def property_set():
    source = simple.Tetrahedralize(Input=P.wavelet())
    v = P.view()
    display = uncoloured(source, v)
    display.Representation = P.REPRESENTATION
    check(list(display.ColorArrayName) == ["POINTS", "RTData"],
          "display.Representation = ...: coloured by %s" % list(display.ColorArrayName))
    first_frame(display, v, "PropertySet")


def keeps_colouring():
    source = simple.Calculator(Input=simple.Tetrahedralize(Input=P.wavelet()),
                               ResultArrayName="Doubled", Function="2*RTData")
    v = P.view()
    display = simple.Show(source, v)
    simple.ColorBy(display, ("POINTS", "Doubled"))
    lut = simple.GetColorTransferFunction("Doubled")
    lut.RescaleTransferFunction(100.0, 300.0)
    simple.GetOpacityTransferFunction("Doubled").RescaleTransferFunction(100.0, 300.0)
    before = ranges("Doubled")
    display.SetRepresentationType(P.REPRESENTATION)
    check(list(display.ColorArrayName) == ["POINTS", "Doubled"],
          "an array chosen before the switch stays: %s" % list(display.ColorArrayName))
    check(ranges("Doubled") == before, "and so does its map's range %s" % (before,))
    first_frame(display, v, "KeepsColouring")


def state_file(coloured):
    name = "StateFile" if coloured else "StateAsSaved"
    state = os.path.join(temp, "TestParaViewAutoColor-%s.pvsm" % name)
    saved_png = os.path.join(temp, "TestParaViewAutoColor-%s-saved.png" % name)
    loaded_png = os.path.join(temp, "TestParaViewAutoColor-%s-loaded.png" % name)
    if not load:
        source = simple.Tetrahedralize(Input=P.wavelet())
        v = P.view()
        display = uncoloured(source, v)
        display.SetRepresentationType(P.REPRESENTATION)
        if not coloured:
            simple.ColorBy(display, None)
        P.set_camera(v)
        P.screenshot(v, saved_png)
        messages.take()
        simple.SaveState(state)
        child = subprocess.run([os.environ.get("PPI_PVPYTHON", "pvpython"),
                                os.path.abspath(__file__), plugin, temp, case, "--load"],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               timeout=120)
        print("".join("  load: " + line + "\n" for line in child.stdout.splitlines()), end="")
        check(child.returncode == 0, "loading the state in a fresh pvpython (exit code %d)"
              % child.returncode)
        return
    simple.LoadState(state)
    source = simple.FindSource("Tetrahedralize1")
    v = simple.GetActiveView()
    display = simple.GetDisplayProperties(source, v)
    check(display.Representation == P.REPRESENTATION, "the representation is restored")
    image = P.screenshot(v, loaded_png)
    if coloured:
        check(list(display.ColorArrayName) == ["POINTS", "RTData"],
              "the colouring is restored: %s" % list(display.ColorArrayName))
        expected = data_range(source, "POINTS", "RTData")
        color, opacity = ranges("RTData")
        check(color == expected and opacity == expected,
              "the map and the opacity function keep the array's range %s" % expected)
        error = S.compare_with_baseline(image, saved_png)
        check(error <= S.IMAGE_THRESHOLD, "the first frame after loading is the saved one "
              "(image error %g)" % error)
        errors = messages.take()
        check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:2]))
    else:
        check(display.ColorArrayName[1] == "",
              "the display stays uncoloured, as saved: %s" % list(display.ColorArrayName))
        P.screenshot(v, loaded_png)
        errors = messages.take()
        check(len(errors) == 1 and "No array to volume render" in errors[0],
              "one 'No array' message over two frames (%d: %s)" % (len(errors), errors[:2]))


CASES = {"PointArray": point_array, "CellArray": cell_array, "PropertySet": property_set,
         "KeepsColouring": keeps_colouring, "StateFile": lambda: state_file(True),
         "StateAsSaved": lambda: state_file(False)}
if case in CASES:
    CASES[case]()
else:
    print("no case %r; the cases: %s" % (case, " ".join(CASES)))
P.finish(checks)
