"""The mapper renders the continuous transfer function the user defined, in its
colour space and scale: for each case (argv[1]) below, on a random Delaunay
mesh, with 2- and 3-node functions, linear and log10 scales (the log cases on
data spread over two decades), the mapper's float image is within 1/1024 of
the exact reference of the CONTINUOUS function at every pixel both cover.

The truth is built independently of the mapper's conversion (which the exact
reference shares, so the reference of the user's property would prove nothing
here): ppi_scenes.continuous_property samples the user's function itself
(vtkColorTransferFunction::GetTable, not virtual: the continuous function in
its colour space and scale, under the bands of a discretized one;
vtkPiecewiseFunction::GetValue) over the data range into an RGB, linear
function of hundreds to thousands of nodes, each step within 5e-6 in colour and 2e-7 in opacity of the function at
7 points inside it (jumps resolved to the last bit of a double), and the
reference integrates that piecewise-linear function exactly. An image of a
function within dc in colour and do in opacity of another is within
dc + 2 do L / unit of the other's (L the longest ray in the mesh, here <= the
cube's diagonal, unit the unit distance; ppi_scenes.truth_error_bound), which
the test checks is <= 1e-5: the truth is the continuous integral to 1e-5, so
the 1/1024 is the mapper's error alone.

Each case also checks that it can fail: the same nodes interpolated in RGB
(or on a linear scale, or with the default midpoint and sharpness) give an
image off by more than 4/1024, so a conversion that ignored the case would be
caught (RGB on a linear scale, the function as it is, is the control).

Cases: RGB, HSV (HSVWrap off), HSVWrap, Lab, CIEDE2000, Diverging, Step
(the colour of an interval is its second node's: a jump at each node);
ColourMidpointSharpness, OpacityMidpointSharpness (smooth shapes: sharpness
below 1); SharpnessOne (a step at an interval's midpoint, colour and
opacity); OpacityLogScale (vtkPiecewiseFunction::UseLogScale); Discretized (a
vtkDiscretizableColorTransferFunction of 8 bands: the continuous function
under them); RangeColours (above/below-range colours, colour and opacity
nodes spanning the same part of the data); RangeColoursInsideNodes (the same
with the opacity's nodes beyond the colour's, so the colour's range ends
between nodes). A render that takes more than 120 s (the conversion) ends the
case as a failure.
Usage: TestColourSpaces.py CASE"""
import faulthandler
import sys
import time

import numpy as np
import vtk

import ppi_scenes as S
from ppi_check import Checks

TOLERANCE = 1 / 1024.0
TEETH = 4 / 1024.0  # a wrong conversion of the case is off by more than this
UNIT = 0.3
SIZE = 96
LENGTH = 3 ** 0.5  # the longest ray in the unit cube
RENDER_LIMIT = 120

# colours chosen so that every space differs: hue differences above 1/2 (HSV
# wrap or not), saturated ends (Lab, Diverging through white)
COLOURS = {
    2: [(0.0, (0.90, 0.10, 0.85)), (1.0, (0.95, 0.55, 0.05))],
    3: [(0.0, (0.90, 0.10, 0.85)), (0.45, (0.95, 0.55, 0.05)), (1.0, (0.10, 0.80, 0.90))],
}
DIVERGING = {
    2: [(0.0, (0.230, 0.299, 0.754)), (1.0, (0.706, 0.016, 0.150))],
    3: [(0.0, (0.230, 0.299, 0.754)), (0.4, (0.706, 0.016, 0.150)), (1.0, (0.10, 0.70, 0.20))],
}

checks = Checks()
check = checks.check
base = S.random_mesh()
values = np.array([base.GetPointData().GetScalars().GetValue(i)
                   for i in range(base.GetNumberOfPoints())])


def mesh(scale):
    """The random mesh with s (linear) or 10^(3 s) (two decades, log)."""
    grid = vtk.vtkUnstructuredGrid()
    grid.DeepCopy(base)
    arr = vtk.vtkDoubleArray()
    arr.SetName("s")
    for v in (values if scale == "linear" else 10.0 ** (3.0 * values)):
        arr.InsertNextValue(float(v))
    grid.GetPointData().SetScalars(arr)
    return grid


def at(t, lo, hi, scale):
    """Normalized position t in [0, 1] over [lo, hi], uniform in the scale."""
    return lo + t * (hi - lo) if scale == "linear" else lo * (hi / lo) ** t


def make_property(lo, hi, scale, nodes, space, colour_scale=None, opacity=None,
                  colour_shape=None, discretizable=False, opacity_log=False):
    prop = vtk.vtkVolumeProperty()
    ctf = vtk.vtkDiscretizableColorTransferFunction() if discretizable \
        else vtk.vtkColorTransferFunction()
    table = DIVERGING if space == "Diverging" else COLOURS
    for k, (t, c) in enumerate(table[nodes]):
        mid, sharp = colour_shape[k] if colour_shape else (0.5, 0.0)
        ctf.AddRGBPoint(at(t, lo, hi, scale), *c, mid, sharp)
    if space == "HSV":
        ctf.SetColorSpaceToHSV()
        ctf.HSVWrapOff()
    elif space == "HSVWrap":
        ctf.SetColorSpaceToHSV()
        ctf.HSVWrapOn()
    else:
        getattr(ctf, "SetColorSpaceTo" + space)()
    if (colour_scale or scale) == "log10":
        ctf.SetScaleToLog10()
    if discretizable:
        ctf.DiscretizeOn()
        ctf.SetNumberOfValues(8)
        ctf.Build()
    pwf = vtk.vtkPiecewiseFunction()
    for t, o, mid, sharp in (opacity or [(0.0, 0.15, 0.5, 0.0), (1.0, 0.5, 0.5, 0.0)]):
        pwf.AddPoint(at(t, lo, hi, scale), o, mid, sharp)
    pwf.SetUseLogScale(opacity_log)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(pwf)
    prop.SetScalarOpacityUnitDistance(UNIT)
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    return prop


def compare(name, scale, prop, wrong=None):
    """ours vs the continuous truth (every pixel both cover); `wrong`: a property
    the case must tell apart from prop (its truth off by more than TEETH)."""
    grid = mesh(scale)
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    sc = S.Scene(grid, prop, S.vtkPartialPreIntegrationMapper(), size=(SIZE, SIZE))
    sc.default_view()
    # a conversion slower than RENDER_LIMIT seconds ends the test (with this line)
    print("%s: rendering (the test stops if that takes more than %d s)" % (name, RENDER_LIMIT),
          flush=True)
    faulthandler.dump_traceback_later(RENDER_LIMIT, exit=True)
    start = time.perf_counter()
    sc.window.Render()
    seconds = time.perf_counter() - start
    faulthandler.cancel_dump_traceback_later()
    ours = sc.float_image()
    truth, stats = S.continuous_property(prop, (lo, hi))
    exact = S.exact_image(sc, truth)
    both = (ours[..., 3] > 0) & (exact[..., 3] > 0)
    err = float(np.abs(ours - exact)[both].max()) if both.any() else 1.0
    bound = stats["bound"](LENGTH, UNIT)
    print("%s: truth %d nodes (%d jumps), within %.1e colour, %.1e opacity: image within %.1e; "
          "mapper %d pieces for %d cells, %.2f s" % (name, stats["nodes"], stats["jumps"],
                                                      stats["colour"], stats["opacity"], bound,
                                                      sc.mapper.GetNumberOfPiecesRendered(),
                                                      sc.mapper.GetNumberOfCellsRendered(),
                                                      seconds))
    check(bound <= 1e-5, "%s: the truth is the continuous integral within %.1e <= 1e-5"
          % (name, bound))
    check(both.sum() > 2000 and np.isfinite(ours).all(),
          "%s: the volume is drawn (%d pixels), no NaN" % (name, both.sum()))
    check(err <= TOLERANCE, "%s: max error %.2e (%.2f/1024) <= 1/1024 against the continuous "
          "function" % (name, err, err * 1024))
    if wrong is not None:
        other, _ = S.continuous_property(wrong, (lo, hi))
        teeth = float(np.abs(S.exact_image(sc, other) - exact)[both].max())
        check(teeth > TEETH, "%s: the case has teeth: ignoring it would be off by %.2e "
              "(%.1f/1024 > 4/1024)" % (name, teeth, teeth * 1024))
    return sc, ours, exact


def colour_space_case(space):
    for scale in ("linear", "log10"):
        for nodes in (2, 3):
            lo, hi = mesh(scale).GetPointData().GetScalars().GetRange()
            name = "%s, %s, %d nodes" % (space, scale, nodes)
            wrong = None
            if space != "RGB":
                wrong = make_property(lo, hi, scale, nodes, "RGB")
            elif scale == "log10":
                wrong = make_property(lo, hi, scale, nodes, "RGB", colour_scale="linear")
            compare(name, scale, make_property(lo, hi, scale, nodes, space), wrong)


def colour_midpoint_sharpness():
    shapes = {2: [(0.25, 0.6), (0.5, 0.0)], 3: [(0.7, 0.3), (0.3, 0.9), (0.5, 0.0)]}
    for space in ("RGB", "Lab"):
        for scale in ("linear", "log10"):
            for nodes in (2, 3):
                lo, hi = mesh(scale).GetPointData().GetScalars().GetRange()
                compare("%s midpoint/sharpness, %s, %d nodes" % (space, scale, nodes), scale,
                        make_property(lo, hi, scale, nodes, space, colour_shape=shapes[nodes]),
                        make_property(lo, hi, scale, nodes, space))


def opacity_midpoint_sharpness():
    shapes = {
        "2 nodes": [(0.0, 0.05, 0.25, 0.6), (1.0, 0.7, 0.5, 0.0)],
        "3 nodes": [(0.0, 0.05, 0.7, 0.3), (0.5, 0.7, 0.3, 0.9), (1.0, 0.1, 0.5, 0.0)],
    }
    for scale in ("linear", "log10"):
        lo, hi = mesh(scale).GetPointData().GetScalars().GetRange()
        for label, opacity in shapes.items():
            plain = [(t, o, 0.5, 0.0) for t, o, _, _ in opacity]
            compare("opacity midpoint/sharpness, %s, %s" % (scale, label), scale,
                    make_property(lo, hi, scale, 2, "RGB", opacity=opacity),
                    make_property(lo, hi, scale, 2, "RGB", opacity=plain))


def sharpness_one():
    """Sharpness 1: a step at the midpoint of an interval, in the colour (RGB)
    and in the opacity."""
    for scale in ("linear", "log10"):
        lo, hi = mesh(scale).GetPointData().GetScalars().GetRange()
        compare("colour sharpness 1, %s" % scale, scale,
                make_property(lo, hi, scale, 2, "RGB", colour_shape=[(0.4, 1.0), (0.5, 0.0)]),
                make_property(lo, hi, scale, 2, "RGB"))
        compare("opacity sharpness 1, %s" % scale, scale,
                make_property(lo, hi, scale, 2, "RGB",
                              opacity=[(0.0, 0.05, 0.4, 1.0), (1.0, 0.6, 0.5, 0.0)]),
                make_property(lo, hi, scale, 2, "RGB",
                              opacity=[(0.0, 0.05, 0.5, 0.0), (1.0, 0.6, 0.5, 0.0)]))


def opacity_log_scale():
    lo, hi = mesh("log10").GetPointData().GetScalars().GetRange()
    opacity = {2: [(0.0, 0.02, 0.5, 0.0), (1.0, 0.7, 0.5, 0.0)],
               3: [(0.0, 0.02, 0.5, 0.0), (0.5, 0.7, 0.5, 0.0), (1.0, 0.1, 0.5, 0.0)]}
    for colour_scale in ("linear", "log10"):
        for nodes in (2, 3):
            compare("opacity log scale, colour %s, %d nodes" % (colour_scale, nodes), "log10",
                    make_property(lo, hi, "log10", nodes, "RGB", colour_scale=colour_scale,
                                  opacity=opacity[nodes], opacity_log=True),
                    make_property(lo, hi, "log10", nodes, "RGB", colour_scale=colour_scale,
                                  opacity=opacity[nodes]))


def discretized():
    for scale in ("linear", "log10"):
        for nodes in (2, 3):
            lo, hi = mesh(scale).GetPointData().GetScalars().GetRange()
            prop = make_property(lo, hi, scale, nodes, "Lab", discretizable=True)
            # the bands themselves, as a step function, must be told apart
            bands = make_property(lo, hi, scale, nodes, "Lab")
            ctf = bands.GetRGBTransferFunction(0)
            ctf.RemoveAllPoints()
            lut = prop.GetRGBTransferFunction(0)
            rgb = [0.0] * 3
            for k in range(8):
                t0, t1 = k / 8.0, (k + 1) / 8.0
                lut.GetColor(at(0.5 * (t0 + t1), lo, hi, scale), rgb)
                ctf.AddRGBPoint(at(t0, lo, hi, scale), *rgb, 0.5, 1.0 if k < 7 else 0.0)
            ctf.SetColorSpaceToRGB()
            compare("discretized (8 bands), Lab, %s, %d nodes" % (scale, nodes), scale, prop, bands)


def range_colours(opacity_range, label):
    """Colour nodes over the middle half of the data range, above- and
    below-range colours; the opacity nodes at opacity_range (normalized)."""
    for scale in ("linear", "log10"):
        lo, hi = mesh(scale).GetPointData().GetScalars().GetRange()

        def prop_for(use):
            o0, o1 = opacity_range
            prop = make_property(lo, hi, scale, 2, "Lab",
                                 opacity=[(o0, 0.2, 0.5, 0.0), (o1, 0.5, 0.5, 0.0)])
            ctf = prop.GetRGBTransferFunction(0)
            ctf.RemoveAllPoints()
            for t, c in COLOURS[2]:
                ctf.AddRGBPoint(at(0.25 + 0.5 * t, lo, hi, scale), *c)
            ctf.SetAboveRangeColor(0.1, 0.9, 0.2)
            ctf.SetBelowRangeColor(0.9, 0.9, 0.9)
            ctf.SetUseAboveRangeColor(use)
            ctf.SetUseBelowRangeColor(use)
            return prop
        compare("above/below-range colours, %s, %s" % (scale, label), scale, prop_for(True),
                prop_for(False))


CASES = {
    "RGB": lambda: colour_space_case("RGB"),
    "HSV": lambda: colour_space_case("HSV"),
    "HSVWrap": lambda: colour_space_case("HSVWrap"),
    "Lab": lambda: colour_space_case("Lab"),
    "CIEDE2000": lambda: colour_space_case("LabCIEDE2000"),
    "Diverging": lambda: colour_space_case("Diverging"),
    "Step": lambda: colour_space_case("Step"),
    "ColourMidpointSharpness": colour_midpoint_sharpness,
    "OpacityMidpointSharpness": opacity_midpoint_sharpness,
    "SharpnessOne": sharpness_one,
    "OpacityLogScale": opacity_log_scale,
    "Discretized": discretized,
    "RangeColours": lambda: range_colours((0.25, 0.75), "opacity nodes at the colour's range"),
    "RangeColoursInsideNodes": lambda: range_colours(
        (0.0, 1.0), "opacity nodes beyond the colour's range (its range ends between nodes)"),
}

if len(sys.argv) != 2 or sys.argv[1] not in CASES:
    print("usage: TestColourSpaces.py CASE (%s)" % ", ".join(CASES))
    sys.exit(2)
CASES[sys.argv[1]]()
sys.exit(checks.finish())
