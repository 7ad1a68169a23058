"""Vector arrays are rendered as VTK's projected tetrahedra and ParaView's
Coloring read them: the colour function's VectorMode picks the Euclidean
norm (MAGNITUDE) or one component (COMPONENT, VectorComponent), per point or
per cell, computed in double, then integrated exactly. VTK's own
TestProjectedTetrahedraVectorComponent scene (a tetrahedralized block, the
point coordinates as a 3-component array, colour by Y) and its variants
against the exact reference (every pixel both cover within 1/255 in float),
against the same render driven by a one-component array holding the selected
value, and a component beyond the array: one error, nothing drawn, the next
good render right again.
Usage: TestVectorComponents.py"""
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
source = vtk.vtkCellTypeSource()
source.SetCellType(vtk.VTK_TETRA)
source.SetBlocksDimensions(10, 10, 10)
source.Update()
grid = vtk.vtkUnstructuredGrid()
grid.DeepCopy(source.GetOutput())
coords = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
arr = numpy_to_vtk(coords, deep=True)
arr.SetName("coords")
grid.GetPointData().AddArray(arr)
centres = vtk.vtkCellCenters()
centres.SetInputData(grid)
centres.Update()
cell_coords = vtk_to_numpy(centres.GetOutput().GetPoints().GetData()).astype(np.float64)
carr = numpy_to_vtk(cell_coords, deep=True)
carr.SetName("cell_coords")
grid.GetCellData().AddArray(carr)
errors = []


def property_for(mode, component, top):
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0.0, 0.0)
    opacity.AddPoint(top, 1.0)
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
    color.AddRGBPoint(0.5 * top, 0.9, 0.3, 0.1)  # a bend, so cells are split
    color.AddRGBPoint(top, 0.0, 1.0, 0.0)
    color.SetVectorMode(mode)
    color.SetVectorComponent(component)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(1.0)
    return prop


def render(name, prop, cell=False):
    mapper = S.vtkPartialPreIntegrationMapper()
    mapper.AddObserver(vtk.vtkCommand.ErrorEvent, lambda *a: errors.append(name))
    sc = S.Scene(grid, prop, mapper, size=(120, 120))
    if cell:
        mapper.SetScalarModeToUseCellFieldData()
    else:
        mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray(name)
    sc.renderer.ResetCamera()
    sc.window.Render()
    return sc


def exact(sc, name):
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetArrayName(name)
    out = vtk.vtkFloatArray()
    w, h = sc.window.GetSize()
    checks.check(ref.Render(sc.grid, sc.prop, sc.camera, w, h, out), "the reference renders %s" % name)
    return vtk_to_numpy(out).reshape(h, w, 4)


def as_scalar(name, values, cell):
    a = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    a.SetName(name)
    (grid.GetCellData() if cell else grid.GetPointData()).AddArray(a)


M, C = vtk.vtkScalarsToColors.MAGNITUDE, vtk.vtkScalarsToColors.COMPONENT
cases = [("Y component (VTK's scene)", "coords", False, C, 1, coords[:, 1], 31.0),
         ("X component", "coords", False, C, 0, coords[:, 0], 20.0),
         ("Z component", "coords", False, C, 2, coords[:, 2], 20.0),
         ("magnitude", "coords", False, M, 0, np.linalg.norm(coords, axis=1), 25.0),
         ("cell magnitude", "cell_coords", True, M, 0, np.linalg.norm(cell_coords, axis=1), 25.0),
         ("cell Y component", "cell_coords", True, C, 1, cell_coords[:, 1], 20.0)]
for label, name, cell, mode, comp, values, top in cases:
    sc = render(name, property_for(mode, comp, top), cell)
    img = sc.float_image()
    ref = exact(sc, name)
    both = (img[..., 3] > 0) & (ref[..., 3] > 0)
    err = float(np.abs(img - ref)[both].max()) if both.any() else 1.0
    checks.check(both.sum() > 2000 and err <= 1 / 255.0,
                 "%s: %d pixels, float max error against exact %.2e <= 1/255" % (label, both.sum(), err))
    as_scalar("selected", values, cell)
    sc2 = render("selected", property_for(mode, comp, top), cell)
    d = float(np.abs(sc2.float_image() - img).max())
    checks.check(d <= 1 / 255.0, "%s: equals the render of a one-component array of the same values (%.2e)" % (label, d))
checks.check(not errors, "no error for valid selections (%s)" % errors)

# a component beyond the array: one clear error, nothing drawn; then a good render
bad = property_for(C, 5, 31.0)
messages = []
mapper = S.vtkPartialPreIntegrationMapper()
mapper.AddObserver(vtk.vtkCommand.ErrorEvent, lambda o, e: messages.append(e))
sc = S.Scene(grid, bad, mapper, size=(120, 120))
mapper.SetScalarModeToUsePointFieldData()
mapper.SelectScalarArray("coords")
sc.renderer.ResetCamera()
sc.window.Render()
rgb, _ = sc.rgb()
checks.check(len(messages) == 1 and rgb.max() == 0,
             "component 5 of a 3-component array: %d error, nothing drawn (max %d)" % (len(messages), rgb.max()))
bad.GetRGBTransferFunction(0).SetVectorComponent(1)
sc.window.Render()
img = sc.float_image()
ref = exact(sc, "coords")
both = (img[..., 3] > 0) & (ref[..., 3] > 0)
checks.check(len(messages) == 1 and both.sum() > 2000 and float(np.abs(img - ref)[both].max()) <= 1 / 255.0,
             "the next good render is right")
sys.exit(checks.finish())
