"""The checks of TestParaViewJourney, run inside the ParaView GUI: the test's
event playback (XML) does what a user does (toolbar, Properties panel, Color Map
Editor, dialogs, VCR controls) and, between those, runs one of the step
functions below in the GUI's Python shell: `import ppi_journey as J; J.step('name')`.

Each step writes a screenshot of the view ($PPI_JOURNEY_DIR/NN-name.png) and
checks it:
  * the volume, separated (the mapper's last float image), against the exact
    reference (vtkPartialPreIntegrationReference) of the same grid, transfer
    function, camera and size, with the opaque depth of the slice once there is
    one; and the previous step's exact image must be rejected by the same
    bound (the step changed the picture, the check can tell);
  * the screenshot against that volume image composited over the same view
    with the volume hidden (background, slice), outside the 2D overlays
    (orientation axes, colour legends): the screenshot shows that volume;
  * where a step has no reference (the state reload), the screenshot against
    the one before saving.
The lines go to $PPI_JOURNEY_DIR/verdict.txt (ppi_check's "ok"/"FAIL"), which the
driver reads."""
import os
import sys
import time
import traceback

import numpy as np
import ppi_paraview as P
from paraview import simple
from ppi_check import Checks
from ppi_paraview import S

OUT = os.environ["PPI_JOURNEY_DIR"]
DATA = os.environ["PPI_DATA_DIR"]
# the screenshots' size (File > Save Screenshot), small enough for the exact reference
VIEW_SIZE = [320, 240]
# volume (float, premultiplied) against the exact reference: the bound of the
# other tests (TestPythonImage: 2/255), RMS well below it
EXACT_MAX = 2.0 / 255.0
EXACT_RMS = 0.25 / 255.0
# screenshot against the volume composited over the view without it: 8-bit
# rounding of the two images
PICTURE_MAX = 2.0 / 255.0
checks = Checks()
state = {"previous": None, "exact": {}, "shots": {}}
messages = P.Messages()


def out(name):
    return os.path.join(OUT, name)


def record(ok, what):
    checks.check(ok, what)
    with open(out("verdict.txt"), "a") as f:
        f.write(("ok   " if ok else "FAIL ") + what + "\n")
    return ok


def view():
    return simple.GetActiveView()


def rgb(image):
    w, h, _ = image.GetDimensions()
    return S.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]


def shot(name):
    """The view as the user sees it, written to NN-name.png; (h, w, 3) uint8, row 0 at the bottom."""
    v = view()
    simple.Render(v)
    path = out(name + ".png")
    simple.SaveScreenshot(path, v, ImageResolution=VIEW_SIZE, TransparentBackground=0)
    return rgb(P.read_png(path))


def volumes():
    """The visible displays with our representation."""
    v = view()
    return [d for d in v.Representations if d.GetProperty("Representation") is not None and
            d.Visibility and d.Representation == P.REPRESENTATION]


def underlays(hidden):
    """The view without the `hidden` displays: with its 2D overlays (orientation
    axes, colour legends) and without them. Restores everything."""
    v = view()
    for d in hidden:
        d.Visibility = 0
    with_overlays = shot("underlay")
    axes = v.OrientationAxesVisibility
    bars = [(b, b.Visibility) for b in v.Representations if b.GetXMLName() == "ScalarBarWidgetRepresentation"]
    v.OrientationAxesVisibility = 0
    for b, _ in bars:
        b.Visibility = 0
    without = shot("underlay")
    v.OrientationAxesVisibility = axes
    for b, visible in bars:
        b.Visibility = visible
    for d in hidden:
        d.Visibility = 1
    os.remove(out("underlay.png"))
    return with_overlays, without


def opaque_depth(slice_source):
    """Window depths of the slice alone, drawn in plain VTK with the view's camera."""
    v = view()
    camera = S.vtk.vtkCamera()
    camera.DeepCopy(v.GetClientSideObject().GetActiveCamera())
    geometry = S.vtk.vtkCompositePolyDataMapper2()
    geometry.SetInputDataObject(slice_source.GetClientSideObject().GetOutputDataObject(0))
    actor = S.vtk.vtkActor()
    actor.SetMapper(geometry)
    renderer = S.vtk.vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetActiveCamera(camera)
    window = S.vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*VIEW_SIZE)
    window.AddRenderer(renderer)
    window.Render()
    depth = S.vtk.vtkFloatArray()
    window.GetZbufferData(0, 0, VIEW_SIZE[0] - 1, VIEW_SIZE[1] - 1, depth)
    window.Finalize()
    return depth


def check_step(name, display, slice_source=None, reject=None):
    """The step's screenshot and its checks against the exact reference; the
    exact image of step `reject` (default: the previous step's) must fail them."""
    picture = shot(name)
    v = view()
    volume = P.volume_image(display, v)
    depth = opaque_depth(slice_source) if slice_source is not None else None
    start = time.perf_counter()
    exact = P.exact_image(display, v, depth)
    state["reference_seconds"] = state.get("reference_seconds", 0.0) + time.perf_counter() - start
    e = S.errors(volume, exact)
    record(e["max"] <= EXACT_MAX and e["rms"] <= EXACT_RMS and exact[..., 3].max() > 0.5,
           "%s: the volume against the exact reference: max %.4f, RMS %.5f (bounds %.4f, %.5f)"
           % (name, e["max"], e["rms"], EXACT_MAX, EXACT_RMS))
    reject = reject or state["previous"]
    other = state["exact"].get(reject, np.zeros_like(exact))
    wrong = S.errors(volume, other)["max"]
    record(wrong > EXACT_MAX, "%s: the exact image of %s is rejected (max %.4f)" % (
        name, reject or "an empty view", wrong))
    state["previous"] = name
    state["exact"][name] = exact
    # the screenshot: the volume over what is behind it, outside the overlays
    under, bare = underlays(volumes())
    overlay = np.any(under != bare, axis=2)
    for _ in range(2):
        overlay[1:-1, 1:-1] |= (overlay[:-2, 1:-1] | overlay[2:, 1:-1] |
                                overlay[1:-1, :-2] | overlay[1:-1, 2:])
    composite = volume[..., :3] + (1.0 - volume[..., 3:4]) * (under / 255.0)
    d = np.abs(picture / 255.0 - composite).max(axis=2)
    d[overlay] = 0.0
    if not record(d.max() <= PICTURE_MAX, "%s: the screenshot is that volume over the view "
                  "without it (max %.4f over %d pixels; %d overlay pixels left out)" % (
                      name, d.max(), d.size - int(overlay.sum()), int(overlay.sum()))):
        S.write_png(np.repeat(np.clip(d * 20, 0, 1)[..., None], 3, axis=2),
                    out(name + "-difference.png"))
    state["shots"][name] = picture
    return picture


def reader():
    return simple.FindSource("bluntfinxyz.bin")


def display_of(source):
    return simple.GetDisplayProperties(source, view())


def lut_range(array):
    rgb_points = simple.GetColorTransferFunction(array).RGBPoints
    opacity = simple.GetOpacityTransferFunction(array).Points
    return [rgb_points[0], rgb_points[-4]], [opacity[0], opacity[-4]]


# --- the steps, in the order of the playback ---------------------------------
def setup():
    """A clean verdict."""
    if os.path.exists(out("verdict.txt")):
        os.remove(out("verdict.txt"))


def opened():
    """After File > Open (PLOT3D Reader, Q file in the Properties panel), Apply:
    shown as ParaView shows it (outline, solid colour)."""
    d = display_of(reader())
    record(d.Representation == "Outline" and d.ColorArrayName[1] == "",
           "opened: shown as %s, coloured by %r" % (d.Representation, d.ColorArrayName[1]))
    v = view()
    v.CameraPosition = [-22.3, 25.6, 30.8]
    v.CameraFocalPoint = [3.3, 4.0, 2.0]
    v.CameraViewUp = [0.35, 0.85, -0.4]
    v.CameraViewAngle = 30.0
    picture = shot("01-open")
    record((picture != picture[0, 0]).any(axis=2).mean() > 0.002,
           "opened: the outline shows (%.1f%% of the pixels)"
           % (100 * (picture != picture[0, 0]).any(axis=2).mean()))


def representation():
    """After the Representation toolbar switch."""
    d = display_of(reader())
    color, opacity = lut_range("Density")
    expected = list(reader().PointData["Density"].GetRange())
    record(d.Representation == P.REPRESENTATION and list(d.ColorArrayName) == ["POINTS", "Density"],
           "switched: %s, coloured by %s (the first point array)" % (d.Representation,
                                                                    list(d.ColorArrayName)))
    record(color == expected and opacity == expected,
           "switched: the colour map %s and the opacity function %s span Density's range %s"
           % (color, opacity, expected))
    errors = messages.take()
    record(not errors, "switched: no message (%d: %s)" % (len(errors), errors[:1]))
    check_step("02-representation", d)


def preset():
    """After Color Map Editor > Choose preset > Viridis (matplotlib)."""
    d = display_of(reader())
    lut = simple.GetColorTransferFunction("Density")
    reference = simple.GetColorTransferFunction("JourneyViridisReference")
    reference.ApplyPreset("Viridis (matplotlib)", True)
    reference.RescaleTransferFunction(lut.RGBPoints[0], lut.RGBPoints[-4])
    same = np.allclose(lut.RGBPoints, reference.RGBPoints, atol=1e-6)
    record(same, "preset: the colour map is Viridis (matplotlib) on the same range")
    check_step("03-preset", d)


def rescaled():
    """After Rescale to Custom Range 0.5 .. 3.0."""
    d = display_of(reader())
    color, opacity = lut_range("Density")
    record(color == [0.5, 3.0] and opacity == [0.5, 3.0],
           "rescale: the colour map %s and the opacity function %s span 0.5 .. 3" % (color, opacity))
    check_step("04-rescale", d)


def unit_distance():
    """After Scalar Opacity Unit Distance 1.5 in the Properties panel."""
    d = display_of(reader())
    unit = P.vtk_representation(d).GetActor().GetProperty().GetScalarOpacityUnitDistance()
    record(abs(unit - 1.5) < 1e-12, "unit distance: the volume property has %g" % unit)
    check_step("05-unit-distance", d)


def magnitude():
    """After colouring by Momentum, Magnitude, in the toolbar."""
    d = display_of(reader())
    lut = simple.GetColorTransferFunction("Momentum")
    color, opacity = lut_range("Momentum")
    expected = list(reader().PointData["Momentum"].GetRange(-1))
    record(list(d.ColorArrayName) == ["POINTS", "Momentum"] and lut.VectorMode == "Magnitude",
           "magnitude: coloured by %s, %s" % (list(d.ColorArrayName), lut.VectorMode))
    record(np.allclose(color, expected) and np.allclose(opacity, expected),
           "magnitude: the maps %s, %s span |Momentum|'s range %s" % (color, opacity, expected))
    check_step("06-magnitude", d)


def depth_peeling_for_volumes_off():
    """Before the slice: the view's Depth Peeling for Volumes off (advanced view property).
    The Slice filter's plane widget is translucent; with translucent geometry and this on,
    ParaView draws volumes inside its depth-peeling pass, where the mapper's frames come out
    broken with OpenGL errors (docs/paraview.md, Limits)."""
    view().DepthPeelingForVolumes = 0
    record(view().DepthPeelingForVolumes == 0, "slice: the view's Depth Peeling for Volumes is off")


def sliced():
    """After Filters > Slice, Apply: an opaque slice through the volume."""
    s = simple.FindSource("Slice1")
    sd = display_of(s)
    simple.Hide3DWidgets(proxy=s.SliceType)  # as unticking Show Plane
    record(sd.Visibility == 1 and sd.Opacity == 1.0 and sd.Representation == "Surface" and
           display_of(reader()).Visibility == 1,
           "slice: shown opaque (%s, opacity %g), the volume still shown" % (sd.Representation,
                                                                          sd.Opacity))
    check_step("07-slice", display_of(reader()), s)


def pulse():
    """The time series' reader (named after its files: pulse_..vts, or pulse_0.vts* once
    restored from a state file)."""
    found = [proxy for (name, _), proxy in simple.GetSources().items() if name.startswith("pulse_")]
    return found[0] if len(found) == 1 else None


def animation_ready():
    """After File > Open of the time series, Apply and the Properties panel's
    switch of its display; Blunt Fin hidden (its eye in the Pipeline Browser)."""
    d = display_of(pulse())
    display_of(reader()).Visibility = 0
    record(d.Representation == P.REPRESENTATION and list(d.ColorArrayName) == ["POINTS", "Density"],
           "animation: the series' display switched in the Properties panel: %s, coloured by %s"
           % (d.Representation, list(d.ColorArrayName)))
    times = list(simple.GetAnimationScene().TimeKeeper.TimestepValues)
    record(times == [0.0, 1.0, 2.0, 3.0, 4.0], "animation: time steps %s" % times)


def frame(name, time):
    """A frame of the animation (after the VCR controls) at `time`."""
    t = simple.GetAnimationScene().AnimationTime
    record(t == time, "%s: the animation is at time %g (expected %g)" % (name, t, time))
    check_step(name, display_of(pulse()), simple.FindSource("Slice1"))


def save():
    """Before File > Save State: the picture to come back to."""
    state["shots"]["saved"] = shot("11-saved")


def reloaded():
    """After File > Load State."""
    d = display_of(pulse())
    record(d.Representation == P.REPRESENTATION and list(d.ColorArrayName) == ["POINTS", "Density"]
           and simple.GetAnimationScene().AnimationTime == 4.0,
           "reload: the representation, its array and the time are restored")
    picture = shot("12-reloaded")
    diff = np.abs(picture.astype(int) - state["shots"]["saved"].astype(int)).max()
    record(diff == 0, "reload: the screenshot is the one before saving (largest difference %d)"
           % diff)
    first = state["shots"].get("08-frame-t0")
    if first is not None:
        wrong = np.abs(picture.astype(int) - first.astype(int)).max()
        record(wrong > 2, "reload: and not the first frame's (largest difference %d)" % wrong)
    # and the exact picture, from the restored objects
    check_step("12-reloaded", d, simple.FindSource("Slice1"), reject="08-frame-t0")


def finish():
    errors = messages.take()
    record(not errors and not messages.warnings, "no error or warning in Output Messages during "
           "the journey (%d, %d: %s)" % (len(errors), len(messages.warnings),
                                        (errors + messages.warnings)[:2]))
    with open(out("verdict.txt"), "a") as f:
        f.write("journey finished\n")


def step(name, *args):
    """Runs one step; an exception is a failed check, not a stopped test."""
    start = time.perf_counter()
    sys.__stderr__.write("journey step %s %s\n" % (name, args))  # for the GUI's log
    sys.__stderr__.flush()
    try:
        globals()[name](*args)
        with open(out("verdict.txt"), "a") as f:
            f.write("step %s: %.1f s (exact references so far: %.1f s)\n" % (
                name, time.perf_counter() - start, state.get("reference_seconds", 0.0)))
    except Exception:
        record(False, "%s: %s" % (name, traceback.format_exc().strip().splitlines()[-1]))
        with open(out("verdict.txt"), "a") as f:
            f.write(traceback.format_exc())
