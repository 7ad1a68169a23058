"""Dependent components (vtkVolumeProperty IndependentComponents off), as
vtkProjectedTetrahedraMapper maps them, on VTK's own
TestProjectedTetrahedraVectorComponent scene (a tetrahedralized block of
10^3 cubes):
* 2 components: colour from component 0 through the colour function,
  opacity from component 1 through the opacity function. Both functions bend
  inside the data, so segments cross nodes of both; every pixel both images
  cover within 1/255 (float) of the exact reference, perspective and
  parallel, each integration mode but Average; the image is not the one of
  component 0 alone; with both components equal it is the one-scalar render.
* 4 components, direct RGBA (unsigned char / 255, or float): the same image
  from both types, within 1/255 of the exact reference in both attenuation
  conventions; RGBA sampled per point from a transfer function that is linear
  over the data gives the one-scalar render of that function.
* Cell data, 2 and 4 components: colour and attenuation constant in each
  cell, every pixel both cover within 1/1024 (float) of the exact reference in
  each integration mode; not the point-data image; 2 equal components give the
  one-scalar cell image (ours and the reference).
Writes build/Testing/Temporary/TestDependentComponents_*.png (ours | exact).
Usage: TestDependentComponents.py [output dir]"""
import os
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: F401

import ppi_scenes as S
from ppi_check import Checks

checks = Checks()
check = checks.check
out_dir = sys.argv[1] if len(sys.argv) > 1 else "."
grid = S.vector_component_block()
errors = []


def linear_property():
    """The function the rgba_linear points sample: linear in Y over [0, 10]."""
    prop = S.tf_property([(0.0, 0.0, 1.0, 0.5), (10.0, 1.0, 0.0, 0.5)], [(0.0, 0.05), (10.0, 0.55)], 2.0)
    return prop


def render(name, prop, parallel=False, mode=1, convention=0, cells=False):
    mapper = S.vtkPartialPreIntegrationMapper()
    mapper.AddObserver(vtk.vtkCommand.ErrorEvent, lambda *a: errors.append(name))
    mapper.SetIntegrationMode(mode)
    mapper.SetAttenuationConvention(convention)
    sc = S.Scene(grid, prop, mapper, size=(160, 160))
    if cells:
        mapper.SetScalarModeToUseCellFieldData()
    else:
        mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray(name)
    sc.default_view(azimuth=35, elevation=25, dolly=1.2)
    sc.camera.SetParallelProjection(parallel)
    sc.renderer.ResetCameraClippingRange()
    sc.window.Render()
    return sc


def exact(sc, name, convention=0):
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetArrayName(name)
    ref.SetAttenuationConvention(convention)
    out = vtk.vtkFloatArray()
    w, h = sc.window.GetSize()
    check(ref.Render(sc.grid, sc.prop, sc.camera, w, h, out), "the reference renders %s" % name)
    return vtk_to_numpy(out).reshape(h, w, 4)


def against_exact(label, sc, name, convention=0, png=None):
    img = sc.float_image()
    ref = exact(sc, name, convention)
    both = (img[..., 3] > 0) & (ref[..., 3] > 0)
    err = float(np.abs(img - ref)[both].max()) if both.any() else 1.0
    check(both.sum() > 5000 and err <= 1 / 255.0 and np.isfinite(img).all(),
          "%s: %d pixels, float max error against exact %.2e (%.3f/255) <= 1/255"
          % (label, both.sum(), err, err * 255))
    if png:
        S.write_png(np.concatenate([img, ref], axis=1), os.path.join(out_dir, png))
    return img, ref


# 2 components: colour of component 0, opacity of component 1
for parallel in (False, True):
    for mode, mode_name in ((1, "table"), (2, "exact")):
        label = "2 components (%s, %s)" % ("parallel" if parallel else "perspective", mode_name)
        sc = render("colour_opacity", S.two_component_property(), parallel, mode)
        check(not sc.mapper.GetLastRenderSplit(), label + ": cut cells drawn once (the fragment loop)")
        img, ref = against_exact(label, sc, "colour_opacity",
                                 png=None if parallel or mode != 1 else "TestDependentComponents_2.png")
        if not parallel and mode == 1:
            two = img
sc = render("colour_opacity", S.two_component_property(dependent=False))
d = float(np.abs(sc.float_image() - two).max())
check(d > 0.1, "2 components: not the image of component 0 through both functions (differs by %.2f)" % d)
sc = render("same", S.two_component_property())
same = sc.float_image()
ref_same = exact(sc, "same")
sc1 = render("y", S.two_component_property(dependent=False))
d = float(np.abs(same - sc1.float_image()).max())
dr = float(np.abs(ref_same - exact(sc1, "y")).max())
check(d <= 1 / 255.0 and dr <= 1e-5,
      "2 equal components = the one-scalar image (ours %.2e, the reference %.2e)" % (d, dr))

# 4 components: direct RGBA
direct = S.two_component_property()
for convention, conv_name in ((0, "linear"), (1, "logarithmic")):
    images = []
    for name, kind in (("rgba_u8", "unsigned char"), ("rgba_f", "float")):
        label = "4 components, %s, %s attenuation" % (kind, conv_name)
        sc = render(name, direct, convention=convention)
        img, _ = against_exact(label, sc, name, convention,
                               png="TestDependentComponents_4.png" if convention == 0 and name == "rgba_u8" else None)
        images.append(img)
    d = float(np.abs(images[0] - images[1]).max())
    check(d <= 1e-6, "4 components, %s: unsigned char / 255 and float give one image (%.1e)" % (conv_name, d))
sc = render("rgba_u8", direct, parallel=True)
against_exact("4 components, unsigned char, parallel", sc, "rgba_u8")
sc = render("rgba_linear", direct)
lin = sc.float_image()
sc1 = render("y", linear_property())
d = float(np.abs(lin - sc1.float_image()).max())
check(d <= 1 / 255.0, "RGBA sampled from a function linear over the data = the one-scalar image (%.2e)" % d)

# cell data: colour and attenuation constant in each cell, from the cell's
# components (2: colour of component 0, attenuation of component 1; 4: direct
# RGBA), every pixel both cover within 1/1024 of the exact reference (float)
centres = vtk.vtkCellCenters()
centres.SetInputData(grid)
centres.Update()
cxyz = vtk_to_numpy(centres.GetOutput().GetPoints().GetData()).astype(np.float64)
cx, cy, cz = cxyz[:, 0], cxyz[:, 1], cxyz[:, 2]
for name, values in (("cell_colour_opacity", np.stack([cy, cx], axis=1)),
                     ("cell_same", np.stack([cy, cy], axis=1)), ("cell_y", cy),
                     ("cell_rgba_u8", np.round(255 * np.stack(
                         [cx / 10, cy / 10, 1 - cz / 10, 0.1 + 0.6 * cx / 10 * (1 - cz / 10)],
                         axis=1)).astype(np.uint8))):
    a = S.numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    a.SetName(name)
    grid.GetCellData().AddArray(a)


def render_cells(name, prop, mode=1):
    return render(name, prop, mode=mode, cells=True)


def cell_check(label, sc, name, png=None):
    img = sc.float_image()
    ref = exact(sc, name)
    both = (img[..., 3] > 0) & (ref[..., 3] > 0)
    err = float(np.abs(img - ref)[both].max()) if both.any() else 1.0
    check(sc.mapper.GetLastRenderCellScalars() and both.sum() > 5000 and err <= 1 / 1024.0
          and np.isfinite(img).all(),
          "%s: cell data, %d pixels, float max error against exact %.2e (%.2f/1024) <= 1/1024"
          % (label, both.sum(), err, err * 1024))
    if png:
        S.write_png(np.concatenate([img, ref], axis=1), os.path.join(out_dir, png))
    return img, ref


for mode, mode_name in ((1, "table"), (2, "exact"), (0, "average")):
    sc = render_cells("cell_colour_opacity", S.two_component_property(), mode)
    cell_two, _ = cell_check("2 components of cell data (%s)" % mode_name, sc, "cell_colour_opacity",
                             png="TestDependentComponents_cells_2.png" if mode == 1 else None)
    sc = render_cells("cell_rgba_u8", S.two_component_property(), mode)
    cell_check("4 components (unsigned char) of cell data (%s)" % mode_name, sc, "cell_rgba_u8",
               png="TestDependentComponents_cells_4.png" if mode == 1 else None)
d = float(np.abs(cell_two - two).max())
check(d > 10 / 1024.0, "2 components of cell data: not the point-data image (differs by %.3f)" % d)
sc = render_cells("cell_same", S.two_component_property())
same_img, same_ref = sc.float_image(), exact(sc, "cell_same")
sc1 = render_cells("cell_y", S.two_component_property(dependent=False))
d = float(np.abs(same_img - sc1.float_image()).max())
dr = float(np.abs(same_ref - exact(sc1, "cell_y")).max())
check(d <= 1 / 1024.0 and dr <= 1e-5,
      "2 equal components of cell data = the one-scalar cell image (ours %.2e, the reference %.2e)"
      % (d, dr))
check(not errors, "no error for valid layouts (%s)" % errors)
sys.exit(checks.finish())
