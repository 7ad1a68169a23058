"""pvpython: a problem that leaves the "Partial Pre-Integration" view without a
volume is one readable message that says what to do, printed once however many
frames are rendered, and printed again if it is solved and comes back. One case
per run (one ctest each, TestParaViewMessages.<Case>):
  SolidColor    the display set to Solid Color after the switch: "No array",
                naming the Coloring list
  NoArrays      data without any array: "No array", naming the Calculator
  Component     a colour map component beyond the array's components: names
                the component and the Magnitude
  UnitDistance  Scalar Opacity Unit Distance 0: names the property
  DependentComponents  Map Scalars off on a 3-component array: names the
                setting and the 2 or 4 components VTK maps
  NoOpenGL      a driver that cannot build the mapper's shaders (run with
                LD_PRELOAD=ppiTestShaderlessDriver): names the "Volume"
                representation; the driver's log at most once; nothing drawn
Each case renders FRAMES frames with the problem, checks the messages, solves
it (the picture is then the exact one), brings it back and checks it is
reported once more.
Usage: pvpython TestParaViewMessages.py PLUGIN.so TEMPDIR CASE"""
import os
import sys

import numpy as np
import ppi_paraview as P
from paraview import simple
from ppi_check import Checks
from ppi_paraview import S

plugin, temp, case = sys.argv[1:4]
checks = Checks()
check = checks.check
P.load_plugin(plugin, globals())
messages = P.Messages()
FRAMES = 4
EXACT_MAX = 2.0 / 255.0


def frames(v, name, n=FRAMES):
    """Renders n frames (the camera nudged, so each is a new frame); returns the
    errors printed meanwhile and the last screenshot."""
    for k in range(n):
        v.CameraPosition = [p * (1.0 + 1e-4 * (k % 2)) for p in P.CAMERA["CameraPosition"]]
        image = P.screenshot(v, os.path.join(temp, "TestParaViewMessages-%s.png" % name))
    P.set_camera(v)
    return messages.take(), image


def ours(errors):
    """Our messages among `errors` (the driver's shader log is not ours)."""
    return [e for e in errors if "vtkPartialPreIntegrationRepresentation" in e]


def expect_once(errors, what, *words):
    mine = ours(errors)
    text = mine[0].strip().splitlines()[-1] if mine else "none"
    check(len(mine) == 1 and all(w in text for w in words),
          "%s: one message over %d frames (%d) naming %s: %s"
          % (what, FRAMES, len(mine), ", ".join(repr(w) for w in words), text))


def expect_exact(display, v, what):
    errors, _ = frames(v, what.replace(" ", "_"), 2)
    cells = P.mapper(display).GetNumberOfCellsRendered()
    error = S.errors(P.volume_image(display, v), P.exact_image(display, v))
    check(not errors and cells > 0 and error["max"] <= EXACT_MAX,
          "%s: no message, %d cells drawn, max error %.4f against the exact reference"
          % (what, cells, error["max"]))


def scene(source=None):
    v = P.view()
    display = simple.Show(source or simple.Tetrahedralize(Input=P.wavelet(11)), v)
    display.SetRepresentationType(P.REPRESENTATION)
    P.set_transfer_function(display=display)
    P.set_camera(v)
    return v, display


def round_trip(v, display, name, spoil, mend, *words):
    """Problem (once), solved (exact picture), problem again (once more)."""
    spoil()
    errors, image = frames(v, name)
    expect_once(errors, name, *words)
    brightest = S.vtk_to_numpy(image.GetPointData().GetScalars()).max()
    check(brightest == 0, "%s: nothing drawn (brightest pixel %d)" % (name, brightest))
    mend()
    expect_exact(display, v, "%s solved" % name)
    spoil()
    errors, _ = frames(v, name + "-again")
    expect_once(errors, "%s again" % name, *words)


def solid_color():
    v, display = scene()
    expect_exact(display, v, "the scene")
    round_trip(v, display, "solid colour", lambda: simple.ColorBy(display, None),
               lambda: simple.ColorBy(display, ("POINTS", "RTData")),
               "No array to volume render", "solid colour", "Coloring")


def no_arrays():
    bare = simple.PassArrays(Input=simple.Tetrahedralize(Input=P.wavelet(11)),
                             PointDataArrays=[], CellDataArrays=[])
    v = P.view()
    display = simple.Show(bare, v)
    display.SetRepresentationType(P.REPRESENTATION)
    errors, _ = frames(v, "no_arrays")
    expect_once(errors, "no arrays", "No array to volume render", "no point or cell array",
                "Calculator")


def component():
    vectors = simple.Calculator(Input=simple.Tetrahedralize(Input=P.wavelet(11)),
                                ResultArrayName="V",
                                Function="RTData*iHat+RTData*jHat+RTData*kHat")
    v, display = scene(vectors)
    simple.ColorBy(display, ("POINTS", "V", "X"))
    P.set_transfer_function("V", display=display)
    lut = simple.GetColorTransferFunction("V")
    expect_exact(display, v, "colour by V X")

    def spoil():
        lut.VectorComponent = 3
    round_trip(v, display, "component 3 of 3", spoil, lambda: setattr(lut, "VectorComponent", 0),
               "component 3", "Magnitude")


def unit_distance():
    v, display = scene()
    round_trip(v, display, "unit distance 0",
               lambda: setattr(display, "ScalarOpacityUnitDistance", 0.0),
               lambda: setattr(display, "ScalarOpacityUnitDistance", 1.0),
               "ScalarOpacityUnitDistance", "Scalar Opacity Unit Distance")


def dependent_components():
    """Map Scalars off on a 3-component array makes its components dependent,
    which VTK maps for 2 (colour, opacity) or 4 (RGBA) components only: one
    message naming the setting."""
    vectors = simple.Calculator(Input=simple.Tetrahedralize(Input=P.wavelet(11)),
                                ResultArrayName="V",
                                Function="RTData*iHat+RTData*jHat+RTData*kHat")
    v, display = scene(vectors)
    simple.ColorBy(display, ("POINTS", "V", "X"))
    P.set_transfer_function("V", display=display)
    round_trip(v, display, "Map Scalars off, 3 components",
               lambda: setattr(display, "MapScalars", 0),
               lambda: setattr(display, "MapScalars", 1),
               "dependent components", "Map Scalars", "has 3")


def depth_peeling():
    """A translucent sphere in the volume. With the view's Depth Peeling for
    Volumes on (ParaView's default) VTK draws the volume inside its peels and
    the mapper composites the sphere's layers in depth order with it: no
    error, no warning. Off, VTK draws the volume over the sphere: one warning
    naming the setting, no error, and another picture."""
    pictures = {}
    for peeling in (0, 1):
        v, display = scene()
        v.DepthPeelingForVolumes = peeling
        sphere = simple.Show(simple.Sphere(Center=[0, 0, 0], Radius=6.0), v)
        sphere.Opacity = 0.4
        messages.warnings = []
        errors, image = frames(v, "depth_peeling_%d" % peeling)
        warned = ours(messages.warnings)
        pictures[peeling] = S.vtk_to_numpy(image.GetPointData().GetScalars()).astype(int)
        check(not errors, "depth peeling for volumes %s: no error (%s)" % (
            ("on", "off")[peeling == 0], "; ".join(e.strip().splitlines()[-1] for e in errors)))
        words = ("Depth Peeling for Volumes", "Translucent geometry")
        check(len(warned) == (0 if peeling else 1) and all(w in "".join(warned) for w in words[:1 - peeling]),
              "depth peeling for volumes %s: %d warnings%s" % (
                  ("on", "off")[peeling == 0], len(warned),
                  "" if peeling else " naming " + ", ".join(map(repr, words))))
        simple.Delete(sphere)
        simple.Delete(display)
    check(np.abs(pictures[1] - pictures[0]).max() > 20 and pictures[1].max() > 50,
          "with depth peeling for volumes the sphere is ordered with the volume: another picture "
          "(largest difference %d; brightest %d)" % (np.abs(pictures[1] - pictures[0]).max(), pictures[1].max()))


def no_opengl():
    check("ppiTestShaderlessDriver" in os.environ.get("LD_PRELOAD", ""),
          "runs with the shaderless driver (LD_PRELOAD=%s)" % os.environ.get("LD_PRELOAD", ""))
    v = P.view()
    display = simple.Show(simple.Tetrahedralize(Input=P.wavelet(11)), v)
    simple.Show(simple.Sphere(Center=[0, 0, 0], Radius=3.0), v)  # other geometry still draws
    display.SetRepresentationType(P.REPRESENTATION)
    P.set_transfer_function(display=display)
    P.set_camera(v)
    errors, image = frames(v, "no_opengl")
    expect_once(errors, "a context without the shaders", "OpenGL", "\"Volume\" representation")
    driver = [e for e in errors if e not in ours(errors)]
    check(len(driver) <= 2, "the driver's shader log is printed with the first frame only "
          "(%d messages over %d frames)" % (len(driver), FRAMES))
    check(P.mapper(display).GetNumberOfCellsRendered() == 0, "no cells drawn")
    rgb = S.vtk_to_numpy(image.GetPointData().GetScalars())
    check(rgb.max() > 100, "the view is not black: the sphere draws (brightest %d)" % rgb.max())


CASES = {"SolidColor": solid_color, "NoArrays": no_arrays, "Component": component,
         "UnitDistance": unit_distance, "DependentComponents": dependent_components,
         "DepthPeeling": depth_peeling,
         "NoOpenGL": no_opengl}
if case in CASES:
    CASES[case]()
else:
    print("no case %r; the cases: %s" % (case, " ".join(CASES)))
P.finish(checks)
