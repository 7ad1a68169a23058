"""pvpython: every colour-map preset ParaView ships renders as its continuous
function. Each preset of vtkSMTransferFunctionPresets (the list the Color Map
Editor offers; paraview.simple.GetLookupTableNames() gives the names) is
applied with ApplyPreset(name, rescale=True) to the lookup table of a
tetrahedralized wavelet (11^3 points) coloured by RTData and shown with the
"Partial Pre-Integration" representation (Discretize on, ParaView's default:
the bands are for surfaces, the volume renders the function under them), an
opacity ramp 0.05 -> 0.5 over the data range; the 64x64 screenshot must be
within 2/255 at every pixel of the exact reference of the continuous
function (ppi_scenes.continuous_property of the lookup table and opacity
function the representation renders with, 1e-4 in colour and 1e-5 in
opacity: within 0.1/255 of the continuous integral, ppi_scenes.
truth_error_bound).

Presets with IndexedColors (categorical: a colour per annotated value, no
function of a continuous scalar to integrate; ParaView sets IndexedLookup for
them, which vtkColorTransferFunction::GetTable and thus VTK's own volume
mappers ignore) are skipped, named and counted. A name ParaView ships twice
('Blues') is so for a categorical entry, which is skipped; an applicable
entry that an earlier one of its name hid from ApplyPreset would fail.

The test can fail: for one preset of each colour space other than RGB, the
same nodes interpolated in RGB are off by more than 2/255 somewhere.
All screenshots and their references: TEMPDIR/TestParaViewPresets.png (rows
of screenshot | reference, in preset order).
Usage: pvpython TestParaViewPresets.py PLUGIN.so TEMPDIR"""
import os
import sys
import time

import numpy as np

import ppi_paraview as P
from ppi_check import Checks
from ppi_paraview import S
from paraview import servermanager, simple
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, temp = sys.argv[1:3]
P.load_plugin(plugin, globals())
messages = P.Messages()
checks = Checks()
check = checks.check
start = time.perf_counter()

SIZE = 64
UNIT = 2.5
TOLERANCE = 2.0 / 255
COLOUR_TOLERANCE, OPACITY_TOLERANCE = 1e-4, 1e-5

v = P.view([SIZE, SIZE])
source = simple.Tetrahedralize(Input=P.wavelet(11))
display = P.show(source, v)
# the tests' camera (P.CAMERA, for the 21^3 wavelet) at half the distance
v.CameraPosition = [0.5 * c for c in P.CAMERA["CameraPosition"]]
display.ScalarOpacityUnitDistance = UNIT
mapper = P.mapper(display)
lut = simple.GetColorTransferFunction("RTData")
pwf = simple.GetOpacityTransferFunction("RTData")
lut.Discretize = 1
simple.Render(v)
grid = mapper.GetInput()
lo, hi = grid.GetPointData().GetArray("RTData").GetRange()
lut.RescaleTransferFunction(lo, hi)
pwf.Points = [lo, 0.05, 0.5, 0.0, hi, 0.5, 0.5, 0.0]
camera = v.GetClientSideObject().GetActiveCamera()
length = float(np.linalg.norm(np.subtract(grid.GetBounds()[1::2], grid.GetBounds()[0::2])))

presets = servermanager.vtkSMTransferFunctionPresets.GetInstance()
names = [presets.GetPresetName(i) for i in range(presets.GetNumberOfPresets())]
shots = os.path.join(temp, "TestParaViewPresets")
os.makedirs(shots, exist_ok=True)


def apply(index):
    """ApplyPreset by name; False for an entry whose name an earlier entry has
    (ApplyPreset by name would apply that one)."""
    return names.index(names[index]) == index and lut.ApplyPreset(names[index], True)


def property_of(colour):
    prop = S.vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(pwf.GetClientSideObject())
    prop.SetScalarOpacityUnitDistance(UNIT)
    return prop


def reference(prop):
    truth, stats = S.continuous_property(prop, (lo, hi), COLOUR_TOLERANCE, OPACITY_TOLERANCE)
    out = S.vtk.vtkFloatArray()
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetArrayName("RTData")
    if not ref.Render(grid, truth, camera, SIZE, SIZE, out):
        raise RuntimeError("reference failed")
    return vtk_to_numpy(out).reshape(SIZE, SIZE, 4)[..., :3].astype(np.float64), stats


skipped, results, sheet = [], [], []
teeth_for = {}  # colour space -> (name, screenshot's reference, lut copy)
for index, name in enumerate(names):
    if presets.GetPresetHasIndexedColors(index):
        skipped.append(name)
        continue
    if not apply(index):
        check(False, "preset %d %r: ApplyPreset failed (or an earlier preset has its name)"
              % (index, name))
        continue
    path = os.path.join(shots, "%03d.png" % index)
    simple.SaveScreenshot(path, v, ImageResolution=[SIZE, SIZE], TransparentBackground=0)
    image = P.read_png(path)
    shot = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(SIZE, SIZE, -1)[..., :3] / 255.0
    exact, stats = reference(property_of(lut.GetClientSideObject()))
    error = float(np.abs(shot - exact).max())
    bound = stats["bound"](length, UNIT)
    space = lut.GetProperty("ColorSpace").GetData()
    nodes = len(lut.RGBPoints) // 4
    check(error <= TOLERANCE and bound <= 0.1 / 255,
          "preset %d %r (%s, %d nodes): max error %.2f/255 <= 2/255 (reference within %.2f/255)"
          % (index, name, space, nodes, error * 255, bound * 255))
    results.append(error)
    sheet.append(np.hstack([shot, exact]))
    if space != "RGB" and space not in teeth_for:
        copy = S.vtk.vtkColorTransferFunction()
        copy.DeepCopy(lut.GetClientSideObject())  # the same nodes, interpolated in RGB
        copy.SetColorSpaceToRGB()
        teeth_for[space] = (name, exact, copy)

for space, (name, exact, copy) in sorted(teeth_for.items()):
    rgb, _ = reference(property_of(copy))
    teeth = float(np.abs(rgb - exact).max())
    check(teeth > TOLERANCE, "%s (%s): the same nodes in RGB are off by %.2f/255 > 2/255: the "
          "test can tell the colour space" % (name, space, teeth * 255))

applied = len(results)
print("skipped %d presets with IndexedColors (categorical, not applicable to volume rendering): "
      "%s" % (len(skipped), ", ".join(repr(s) for s in skipped)))
check(applied + len(skipped) == len(names) and applied >= 100,
      "%d presets: %d applied and compared, %d categorical skipped" % (len(names), applied,
                                                                        len(skipped)))
if results:
    print("worst preset error %.2f/255, median %.2f/255" % (255 * max(results),
                                                            255 * float(np.median(results))))
columns = 8
while len(sheet) % columns:
    sheet.append(np.zeros_like(sheet[0]))
rows = [np.hstack(sheet[r:r + columns]) for r in range(0, len(sheet), columns)]
S.write_png(np.vstack(rows[::-1]), os.path.join(temp, "TestParaViewPresets.png"))
errors = messages.take()
check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:3]))
print("%.0f s" % (time.perf_counter() - start))
P.finish(checks)
