"""Scalars far from zero and of any magnitude or array type reach the GPU in
the frame of their range (ppi::ScalarFrame): the same mesh and field, moved
by an offset of up to 1e12 times its range, or scaled to a range of 1e-30 or
1e30, or stored as each integer type, renders as the exact reference does
with the transfer function moved with it: every pixel both cover within
1/1024 in float and 1/255 in the 8-bit window.
Usage: TestScalarOffset.py"""
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
base = S.random_mesh(n_points=300, seed=5)
s = np.array([base.GetPointData().GetScalars().GetValue(i) for i in range(base.GetNumberOfPoints())])


def property_for(offset, scale):
    """A colour map with three nodes and an opacity peak, moved with the data."""
    prop = vtk.vtkVolumeProperty()
    color = vtk.vtkColorTransferFunction()
    for x, r, g, b in ((0.2, 0.2, 0.3, 1.0), (0.6, 1.0, 0.9, 0.2), (1.0, 1.0, 0.1, 0.1)):
        color.AddRGBPoint(offset + x * scale, r, g, b)
    opacity = vtk.vtkPiecewiseFunction()
    for x, o in ((0.2, 0.05), (0.55, 0.05), (0.65, 0.9), (0.75, 0.05), (1.0, 0.05)):
        opacity.AddPoint(offset + x * scale, o)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(0.2)
    return prop


def scene_for(values, vtk_type, offset, scale):
    grid = vtk.vtkUnstructuredGrid()
    grid.DeepCopy(base)
    arr = vtk.vtkDataArray.CreateDataArray(vtk_type)
    arr.SetName("s")
    arr.SetNumberOfTuples(len(values))
    for i, v in enumerate(values):
        arr.SetValue(i, v)
    grid.GetPointData().SetScalars(arr)
    sc = S.Scene(grid, property_for(offset, scale), S.vtkPartialPreIntegrationMapper(), size=(96, 96))
    sc.default_view(dolly=1.2)
    return sc


def compare(name, sc):
    sc.window.Render()
    img = sc.float_image()
    exact = sc.exact()
    both = (img[..., 3] > 0) & (exact[..., 3] > 0)
    err = float(np.abs(img - exact)[both].max()) if both.any() else 1.0
    rgb, _ = sc.rgb()
    err8 = float(np.abs(rgb.astype(float) / 255.0 - exact[..., :3])[both].max()) if both.any() else 1.0
    checks.check(both.sum() > 1000 and np.isfinite(img).all(),
                 "%s: the volume is drawn (%d pixels), no NaN" % (name, both.sum()))
    checks.check(err <= 1 / 1024.0, "%s: float max error %.2e <= 1/1024" % (name, err))
    checks.check(err8 <= 1 / 255.0, "%s: 8-bit max error %.2f/255 <= 1" % (name, err8 * 255))


for offset in (0.0, 1e4, 1e6, 1e8, 1e10, 1e12):
    compare("offset %g, range 1" % offset, scene_for(offset + s, vtk.VTK_DOUBLE, offset, 1.0))
for scale in (1e-30, 1e30):
    compare("range %g" % scale, scene_for(s * scale, vtk.VTK_DOUBLE, 0.0, scale))
    compare("range %g, offset 1e12 ranges" % scale,
            scene_for(1e12 * scale + s * scale, vtk.VTK_DOUBLE, 1e12 * scale, scale))
# integer and other array types, as ParaView delivers them
for name, vtk_type, offset, scale in (("unsigned char", vtk.VTK_UNSIGNED_CHAR, 0, 250),
                                      ("short", vtk.VTK_SHORT, -20000, 30000),
                                      ("int", vtk.VTK_INT, 2 ** 30, 1e6),
                                      ("long long", vtk.VTK_LONG_LONG, 2 ** 52, 1e6),
                                      ("float", vtk.VTK_FLOAT, 1e5, 10.0),
                                      ("double", vtk.VTK_DOUBLE, 1e5, 10.0)):
    values = np.rint(offset + s * scale) if vtk_type not in (vtk.VTK_FLOAT, vtk.VTK_DOUBLE) else offset + s * scale
    if vtk_type == vtk.VTK_FLOAT:
        values = values.astype(np.float32).astype(np.float64)  # what the array holds
    compare("%s array" % name, scene_for([int(v) if vtk_type not in (vtk.VTK_FLOAT, vtk.VTK_DOUBLE) else float(v)
                                          for v in values], vtk_type, offset, scale))
sys.exit(checks.finish())
