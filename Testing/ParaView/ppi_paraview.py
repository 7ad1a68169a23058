"""Scenes shared by the ParaView tests (pvpython, pvbatch, paraview --script); their
checks are ppi_check.Checks (Testing/Python), ended by finish() here.

The scene is the one of the VTK tests (Testing/Python/ppi_scenes.py): VTK's
wavelet, tetrahedralized, with ppi_scenes.wavelet_property()'s transfer
function, so both sides use one definition of it.
"""
import atexit
import os
import sys

from paraview import servermanager, simple
from paraview.simple import (ColorBy, CreateView, Disconnect, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, Render,
                             SaveScreenshot, Show, Tetrahedralize, Wavelet)
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkOutputWindow

import ppi_scenes as S

# Render() would reset the camera of a view's first render (ParaView's tests do the same).
simple._DisableFirstRenderCameraReset()

REPRESENTATION = "Partial Pre-Integration"
PROXY = "PartialPreIntegrationRepresentation"
IMAGE_SIZE = [200, 200]
# Azimuth 30, elevation 20, distance 60 from the wavelet's centre: no view ray
# lies in a coordinate plane of the mesh.
CAMERA = {"CameraPosition": [28.19, 20.52, 48.82], "CameraFocalPoint": [0.0, 0.0, 0.0],
          "CameraViewUp": [-0.171, 0.940, -0.296], "CameraViewAngle": 30.0,
          "CameraParallelProjection": 0}


def load_plugin(path, ns):
    """Loads the plugin unless it is loaded already (PV_PLUGIN_PATH, --plugins)."""
    pxm = servermanager.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
    if not pxm.GetProxyDefinitionManager().HasDefinition("representations", PROXY):
        LoadPlugin(path, ns=ns)
    if not pxm.GetProxyDefinitionManager().HasDefinition("representations", PROXY):
        raise RuntimeError("plugin %s did not define %s" % (path, PROXY))


class Messages:
    """Collects the VTK errors and warnings printed while it is installed."""

    def __init__(self):
        self.errors, self.warnings = [], []
        self._window = vtkOutputWindow.GetInstance()
        self._tags = [self._window.AddObserver(vtkCommand.ErrorEvent, self._error),
                      self._window.AddObserver(vtkCommand.WarningEvent, self._warning)]
        # a Python observer left on the output window crashes the interpreter's exit
        atexit.register(self.close)

    def close(self):
        for tag in self._tags:
            self._window.RemoveObserver(tag)
        self._tags = []

    def _error(self, obj, event, text):
        self.errors.append(text)
    _error.CallDataType = VTK_STRING

    def _warning(self, obj, event, text):
        self.warnings.append(text)
    _warning.CallDataType = VTK_STRING

    def take(self):
        """The errors so far, and forget them."""
        errors, self.errors = self.errors, []
        return errors


def view(size=None):
    """A render view with a black background and no axes."""
    v = CreateView("RenderView")
    v.ViewSize = list(size or IMAGE_SIZE)
    v.OrientationAxesVisibility = 0
    v.UseColorPaletteForBackground = 0
    v.Background = [0.0, 0.0, 0.0]
    return v


def set_camera(v):
    """The tests' camera (after Show(), which resets the camera of an empty view)."""
    for key, value in CAMERA.items():
        setattr(v, key, value)


def wavelet(n=21):
    """VTK's wavelet on an n^3 grid (like ppi_scenes.wavelet before tetrahedralization)."""
    h = n // 2
    return Wavelet(WholeExtent=[-h, n - 1 - h] * 3)


def set_transfer_function(array="RTData", unit_distance=1.0, display=None):
    """ppi_scenes.wavelet_property()'s colour and opacity functions on `array`."""
    prop = S.wavelet_property(unit_distance)
    color, opacity = prop.GetRGBTransferFunction(), prop.GetScalarOpacity()
    lut = GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.Discretize = 0
    node = [0.0] * 6
    points = []
    for i in range(color.GetSize()):
        color.GetNodeValue(i, node)
        points += node[:4]
    lut.RGBPoints = points
    pwf = GetOpacityTransferFunction(array)
    node = [0.0] * 4
    points = []
    for i in range(opacity.GetSize()):
        opacity.GetNodeValue(i, node)
        points += node
    pwf.Points = points
    lut.ScalarRangeInitialized = 1
    pwf.ScalarRangeInitialized = 1
    if display is not None:
        display.ScalarOpacityUnitDistance = unit_distance
    return lut, pwf


def show(source, v, array=("POINTS", "RTData"), representation=REPRESENTATION):
    """Shows `source` in `v` with the new representation (or `representation`)
    and the tests' transfer function."""
    display = Show(source, v)
    ColorBy(display, array)
    if representation not in display.Representation.Available:
        raise RuntimeError("%r is not offered for %s (offered: %s)" % (
            representation, source.GetXMLName(), display.Representation.Available))
    display.SetRepresentationType(representation)
    if display.Representation != representation:
        raise RuntimeError("SetRepresentationType(%r) gave %r" % (representation,
                                                                  display.Representation))
    set_transfer_function(array[1], display=display)
    set_camera(v)
    return display


# the separate opacity array of the default scene (point data, in RTData's range)
OPACITY_ARRAY, OPACITY_FUNCTION = "Op", "150+10*coordsX"


def wavelet_scene(n=21, size=None, representation=None, separate_opacity=False):
    """The default scene in a new view: (view, source, display). With
    separate_opacity, Use Separate Opacity Array on: colour by RTData, opacity
    (through the same opacity function) from the point array OPACITY_ARRAY,
    OPACITY_FUNCTION of the point (a Calculator after the Tetrahedralize)."""
    v = view(size)
    source = Tetrahedralize(Input=wavelet(n))
    if separate_opacity:
        source = simple.Calculator(Input=source, ResultArrayName=OPACITY_ARRAY,
                                   Function=OPACITY_FUNCTION)
    display = show(source, v, representation=representation or REPRESENTATION)
    if separate_opacity:
        display.UseSeparateOpacityArray = 1
        display.OpacityArrayName = ["POINTS", OPACITY_ARRAY]
    return v, source, display


def vtk_representation(display):
    """The vtkPartialPreIntegrationRepresentation behind a display (builtin session)."""
    rep = display.GetClientSideObject().GetActiveRepresentation()
    if rep.GetClassName() != "vtkPartialPreIntegrationRepresentation":
        raise RuntimeError("active representation is a %s" % rep.GetClassName())
    return rep


def mapper(display):
    """The vtkPartialPreIntegrationMapper that renders a display."""
    m = vtk_representation(display).GetActiveVolumeMapper()
    if m.GetClassName() != "vtkPartialPreIntegrationMapper":
        raise RuntimeError("active volume mapper is a %s" % m.GetClassName())
    return m


def screenshot(v, path):
    """Renders `v` and writes it to `path` (PNG); returns the image as vtkImageData."""
    Render(v)
    SaveScreenshot(path, v, ImageResolution=list(v.ViewSize), TransparentBackground=0)
    return read_png(path)


def read_png(path):
    if not os.path.exists(path):
        raise RuntimeError("no image %s" % path)
    reader = S.vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def finish(checks):
    """Ends a pvpython test: prints the checks' closing line (ppi_check.Checks)
    and exits with their verdict."""
    code = checks.finish()
    # pvpython 5.11 crashes in sys.exit() while a session with a render
    # view is still connected (also without this plugin): disconnect first.
    Disconnect()
    sys.exit(code)


def volume_image(display, v):
    """The mapper's last volume-only image: premultiplied float RGBA, (h, w, 4), row 0
    at the bottom (vtkPartialPreIntegrationMapper::GetLastImage)."""
    m = mapper(display)
    array = S.vtk.vtkFloatArray()
    if not m.GetLastImage(v.GetRenderWindow(), array):
        raise RuntimeError("the mapper has no last image")
    w, h = m.GetLastImageSize()
    return S.vtk_to_numpy(array).reshape(h, w, 4).copy()


def exact_image(display, v, opaque_depth=None):
    """The exact reference (vtkPartialPreIntegrationReference) of what the mapper drew
    last: its input, the representation's volume property, the view's camera, the
    size of the mapper's last image; opaque_depth: window depths (vtkFloatArray)."""
    rep = vtk_representation(display)
    m = rep.GetActiveVolumeMapper()
    w, h = m.GetLastImageSize()
    reference = S.vtkPartialPreIntegrationReference()
    reference.SetArrayName(m.GetArrayName() or "")
    reference.SetAttenuationConvention(m.GetAttenuationConvention())
    if opaque_depth is not None:
        reference.SetOpaqueDepth(opaque_depth)
    out = S.vtk.vtkFloatArray()
    if not reference.Render(m.GetInput(), rep.GetActor().GetProperty(),
                            v.GetClientSideObject().GetActiveCamera(),
                            w, h, out):
        raise RuntimeError("the reference failed")
    return S.vtk_to_numpy(out).reshape(h, w, 4).copy()
