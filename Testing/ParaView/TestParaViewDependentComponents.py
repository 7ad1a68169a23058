"""pvpython: the dependent-component settings ParaView 5.11's volume
representation offers for unstructured grids, each against the exact
reference of the same per-point colour and opacity (float read-back, every
pixel both cover within 1/255):
  Use Separate Opacity Array  colour by RTData, opacity from the Opacity Array
                (a scalar; a component of a vector; a component beyond it:
                its magnitude, as the stock representation takes it); the
                expected 2-component array is built here, not taken from
                the representation
  Multi Components Mapping    a 2-component array: colour of component 0,
                opacity of component 1
  Map Scalars off             a 4-component unsigned char array: direct RGBA
And an opacity array that is missing, or of cell data for point colours: one
message each, nothing drawn; then the right image again.
Usage: pvpython TestParaViewDependentComponents.py PLUGIN.so TEMPDIR"""
import os
import sys

import numpy as np
import ppi_paraview as P
from paraview import servermanager, simple
from ppi_check import Checks
from ppi_paraview import S

plugin, temp = sys.argv[1:3]
checks = Checks()
check = checks.check
P.load_plugin(plugin, globals())
messages = P.Messages()

# RTData (colour), Op = 150 + 10 x (a scalar in RTData's range), V = (Op, 120 + 8 y, 0),
# CO = (RTData, Op) and RGBA (unsigned char), CellOp (cell data)
source = simple.Tetrahedralize(Input=P.wavelet(11))
op = simple.Calculator(Input=source, ResultArrayName="Op", Function="150+10*coordsX")
vec = simple.Calculator(Input=op, ResultArrayName="V", Function="(150+10*coordsX)*iHat+(120+8*coordsY)*jHat")
cells = simple.Calculator(Input=vec, AttributeType="Cell Data", ResultArrayName="CellOp", Function="5")
data = simple.ProgrammableFilter(Input=cells)
data.Script = """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
pd = out.GetPointData()
rt = vtk_to_numpy(pd.GetArray('RTData')).astype(np.float64)
x = vtk_to_numpy(out.GetPoints().GetData())[:, 0].astype(np.float64)
co = numpy_to_vtk(np.stack([rt, 150 + 10 * x], axis=1).astype(np.float32), deep=True)
co.SetName('CO')
pd.AddArray(co)
t = (rt - rt.min()) / (rt.max() - rt.min())
u = (x + 5) / 10
rgba = np.round(255 * np.stack([t, 1 - t, u, 0.05 + 0.4 * t * u], axis=1)).astype(np.uint8)
a = numpy_to_vtk(rgba, deep=True)
a.SetName('RGBA')
pd.AddArray(a)
"""
grid = servermanager.Fetch(data)
pd = grid.GetPointData()
rt = S.vtk_to_numpy(pd.GetArray("RTData")).astype(np.float32)
v = P.view()
display = P.show(data, v)
display.ScalarOpacityUnitDistance = 1.0


def expected_array(name, colour, opacity):
    """The 2-component array the stock representation builds (in RTData's type)."""
    arr = S.numpy_to_vtk(np.stack([colour, opacity], axis=1).astype(np.float32), deep=True)
    arr.SetName(name)
    pd.AddArray(arr)
    return name


def compare(what, array, png, data=None, display=display, v=v):
    """The display's image against the exact reference of `array` of `data`
    (default: the fetched data)."""
    data = data or grid
    P.screenshot(v, os.path.join(temp, "TestParaViewDependentComponents-%s.png" % png))
    errors = messages.take()
    m = P.mapper(display)
    img = P.volume_image(display, v)
    w, h = m.GetLastImageSize()
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetArrayName(array)
    ref.SetAttenuationConvention(m.GetAttenuationConvention())
    out = S.vtk.vtkFloatArray()
    prop = P.vtk_representation(display).GetActor().GetProperty()
    ok = ref.Render(data, prop, v.GetClientSideObject().GetActiveCamera(), w, h, out)
    exact = S.vtk_to_numpy(out).reshape(h, w, 4)
    both = (img[..., 3] > 0) & (exact[..., 3] > 0)
    err = float(np.abs(img - exact)[both].max()) if both.any() else 1.0
    check(ok and not errors and not prop.GetIndependentComponents() and both.sum() > 3000
          and err <= 1 / 255.0,
          "%s: dependent, %d pixels, float max error %.2e (%.3f/255) against the exact "
          "reference, no message (%s)" % (what, both.sum(), err, err * 255,
                                         "; ".join(e.strip().splitlines()[-1] for e in errors)))
    S.write_png(np.concatenate([img, exact], axis=1),
                os.path.join(temp, "TestParaViewDependentComponents-%s-float.png" % png))
    return img


plain = None
P.screenshot(v, os.path.join(temp, "TestParaViewDependentComponents-plain.png"))
plain = P.volume_image(display, v)
x = S.vtk_to_numpy(grid.GetPoints().GetData())[:, 0]
vv = S.vtk_to_numpy(pd.GetArray("V")).astype(np.float64)
display.UseSeparateOpacityArray = 1
display.OpacityArrayName = ["POINTS", "Op"]
img = compare("Use Separate Opacity Array, Op",
              expected_array("e_op", rt, S.vtk_to_numpy(pd.GetArray("Op"))), "op")
check(np.abs(img - plain).max() > 0.05,
      "the separate opacity changes the image (by %.2f)" % np.abs(img - plain).max())
display.OpacityArrayName = ["POINTS", "V"]
display.OpacityComponent = 1
compare("Use Separate Opacity Array, V component 1", expected_array("e_v1", rt, vv[:, 1]), "v1")
display.OpacityComponent = 3
compare("Use Separate Opacity Array, V component 3 (its magnitude)",
        expected_array("e_vm", rt, np.linalg.norm(vv, axis=1)), "vmag")

# bad opacity arrays: one message, nothing drawn, then right again
for what, array in (("a missing opacity array", ["POINTS", "NoSuchArray"]),
                    ("a cell opacity array for point colours", ["CELLS", "CellOp"])):
    display.OpacityArrayName = array
    for k in range(3):
        v.CameraPosition = [p * (1.0 + 1e-4 * (k % 2)) for p in P.CAMERA["CameraPosition"]]
        image = P.screenshot(v, os.path.join(temp, "TestParaViewDependentComponents-bad.png"))
    P.set_camera(v)
    errors = messages.take()
    mine = [e for e in errors if "vtkPartialPreIntegrationRepresentation" in e]
    brightest = S.vtk_to_numpy(image.GetPointData().GetScalars()).max()
    check(len(mine) == 1 and len(errors) == 1 and "Opacity Array" in mine[0] and brightest == 0,
          "%s: one message over 3 frames (%d, %d in all), nothing drawn (brightest %d): %s"
          % (what, len(mine), len(errors), brightest,
             mine[0].strip().splitlines()[-1] if mine else "none"))
    display.OpacityArrayName = ["POINTS", "Op"]
    display.OpacityComponent = 0
    compare("%s, then Op again" % what, "e_op", "op-again")
display.UseSeparateOpacityArray = 0

# A multiblock of two blocks (the data, and the data moved by SHIFT along x)
# with Use Separate Opacity Array: the expected array built here from the
# mapper's input (its points and RTData, the opacity of each point of its
# block's original position); then a block without the opacity array, and a
# cell opacity array for point colours: one message each (the blocks counted),
# nothing drawn.
SHIFT = 11.0
moved = simple.Transform(Input=data)
moved.Transform.Translate = [SHIFT, 0.0, 0.0]
blocks = simple.GroupDatasets(Input=[data, moved])
v2 = P.view()
display2 = P.show(blocks, v2)
display2.ScalarOpacityUnitDistance = 1.0
v2.CameraFocalPoint = [SHIFT / 2, 0.0, 0.0]
v2.CameraPosition = [SHIFT / 2 + 28.19, 20.52, 48.82]
display2.UseSeparateOpacityArray = 1
display2.OpacityArrayName = ["POINTS", "Op"]
P.Render(v2)
merged = S.vtk.vtkUnstructuredGrid()
merged.ShallowCopy(P.mapper(display2).GetInput())
mx = S.vtk_to_numpy(merged.GetPoints().GetData())[:, 0].astype(np.float64)
mrt = S.vtk_to_numpy(merged.GetPointData().GetArray("RTData")).astype(np.float64)
check(merged.GetNumberOfCells() == 2 * grid.GetNumberOfCells() and (mx > SHIFT / 2).sum() == len(mx) // 2,
      "multiblock: the mapper draws both blocks (%d cells, %d points of the moved one)"
      % (merged.GetNumberOfCells(), (mx > SHIFT / 2).sum()))
mop = 150 + 10 * (mx - np.where(mx > SHIFT / 2, SHIFT, 0.0))
arr = S.numpy_to_vtk(np.stack([mrt, mop], axis=1).astype(np.float32), deep=True)
arr.SetName("e_blocks")
merged.GetPointData().AddArray(arr)
compare("multiblock, Use Separate Opacity Array, Op", "e_blocks", "blocks", data=merged,
        display=display2, v=v2)
without = simple.PassArrays(Input=moved, PointDataArrays=["RTData"], CellDataArrays=[])
blocks_bad = simple.GroupDatasets(Input=[data, without])
for what, source, array, count in (
        ("a multiblock with a block without the opacity array", blocks_bad, ["POINTS", "Op"], "1 of the 2"),
        ("a multiblock, a cell opacity array for point colours", blocks, ["CELLS", "CellOp"], "2 of the 2")):
    display2.Input = source
    display2.OpacityArrayName = array
    for k in range(3):
        v2.CameraPosition = [SHIFT / 2 + 28.19 * (1.0 + 1e-4 * (k % 2)), 20.52, 48.82]
        image = P.screenshot(v2, os.path.join(temp, "TestParaViewDependentComponents-blocks-bad.png"))
    errors = messages.take()
    mine = [e for e in errors if "vtkPartialPreIntegrationRepresentation" in e]
    brightest = S.vtk_to_numpy(image.GetPointData().GetScalars()).max()
    check(len(mine) == 1 and len(errors) == 1 and count + " blocks" in mine[0] and brightest == 0,
          "%s: one message over 3 frames (%d, %d in all) counting %s blocks, nothing drawn "
          "(brightest %d): %s" % (what, len(mine), len(errors), count, brightest,
                                  mine[0].strip().splitlines()[-1] if mine else "none"))
display2.Input = blocks
display2.OpacityArrayName = ["POINTS", "Op"]
v2.CameraPosition = [SHIFT / 2 + 28.19, 20.52, 48.82]
compare("multiblock, then Op again", "e_blocks", "blocks-again", data=merged, display=display2, v=v2)
simple.Hide(blocks, v2)

# Multi Components Mapping: (RTData, Op) as one 2-component array
simple.ColorBy(display, ("POINTS", "CO"))
P.set_transfer_function("CO", display=display)
display.MultiComponentsMapping = 1
compare("Multi Components Mapping, 2 components", "CO", "multi")
display.MultiComponentsMapping = 0

# Map Scalars off: direct RGBA
simple.ColorBy(display, ("POINTS", "RGBA"))
display.MapScalars = 0
compare("Map Scalars off, RGBA unsigned char", "RGBA", "rgba")
P.finish(checks)
