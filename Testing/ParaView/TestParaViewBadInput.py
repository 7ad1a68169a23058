"""pvpython: bad input to the "Partial Pre-Integration" representation gives a
clear error (or nothing to draw), never a crash, and leaves it usable. One
case per run (one ctest each, TestParaViewBadInput.<Case>):
  IntegrationMode    IntegrationMode 7: an error naming the value; the mapper
                     clamps it to its largest mode (Exact)
  PsiTableSize       PsiTableSize 1 and 5000: an error naming the value; the
                     mapper keeps 512
  OtherMapper        SetActiveVolumeMapper('Projected tetra'): refused with an
                     error, ours stays active and renders without error
  NoScalars          a grid without scalars: the mapper says so
  EmptyGrid          an empty grid: nothing drawn, no error
  TrianglesOnly      a grid of triangles only: nothing drawn, one error saying
                     it has no 3D cells
  ColouredTriangles  the same, coloured by an array
  PolygonalData      the representation is not offered for polygonal data (as
                     the stock Volume representation is not)
The cases that start from the default scene first check that it renders
without error.
Usage: pvpython TestParaViewBadInput.py PLUGIN.so TEMPDIR CASE"""
import os
import sys

import ppi_paraview as P
from paraview import simple
from ppi_check import Checks

plugin, temp, case = sys.argv[1:4]
checks = Checks()
check = checks.check
P.load_plugin(plugin, globals())
messages = P.Messages()


def render(v, name):
    return P.screenshot(v, os.path.join(temp, "TestParaViewBadInput-%s.png" % name))


def expect_error(what, *words):
    errors = messages.take()
    ok = bool(errors) and all(any(w in e for e in errors) for w in words)
    check(ok, "%s: error %s" % (what, (errors[0].strip().splitlines()[-1] if errors else "none")))


def expect_no_error(what):
    errors = messages.take()
    check(not errors, "%s: no error (%d: %s)" % (what, len(errors), errors[:2]))


def default_scene():
    """The default scene (11^3 wavelet), rendered without error: (view, source, display)."""
    v, source, display = P.wavelet_scene(11)
    render(v, "start")
    expect_no_error("the default scene")
    return v, source, display


# Settings out of the mapper's range: an error that names the value; the
# mapper clamps it to its range.
def integration_mode():
    v, source, display = default_scene()
    mapper = P.mapper(display)
    display.IntegrationMode = 7
    render(v, "mode7")
    expect_error("IntegrationMode = 7", "IntegrationMode = 7", "not accepted")
    check(mapper.GetIntegrationMode() == 2, "IntegrationMode clamped to the largest mode, %d (Exact)" % mapper.GetIntegrationMode())


def psi_table_size():
    v, source, display = default_scene()
    mapper = P.mapper(display)
    for size in (1, 5000):
        display.PsiTableSize = size
        render(v, "psi%d" % size)
        expect_error("PsiTableSize = %d" % size, "PsiTableSize", str(size))
        clamped = min(max(size, 2), 4096)  # the mapper clamps every setting to its range
        check(mapper.GetPsiTableSize() == clamped, "PsiTableSize clamped to %d" % mapper.GetPsiTableSize())


# Another mapper than ours: refused, ours stays active.
def other_mapper():
    v, source, display = default_scene()
    rep = P.vtk_representation(display)
    rep.SetActiveVolumeMapper("Projected tetra")
    expect_error("SetActiveVolumeMapper('Projected tetra')", "Partial Pre-Integration", "Volume")
    check(rep.GetActiveVolumeMapper().GetClassName() == "vtkPartialPreIntegrationMapper",
          "the active mapper is still a %s" % rep.GetActiveVolumeMapper().GetClassName())
    render(v, "after")
    expect_no_error("rendering afterwards")


# No scalars at all: the mapper says so.
def no_scalars():
    bare = simple.PassArrays(Input=simple.Tetrahedralize(Input=P.wavelet(11)), PointDataArrays=[],
                             CellDataArrays=[])
    v2 = P.view()
    d2 = simple.Show(bare, v2)
    d2.SetRepresentationType(P.REPRESENTATION)
    render(v2, "noscalars")
    expect_error("a grid without scalars", "No array to volume render")


# Nothing to draw: an empty grid, and a grid of triangles only.
def nothing_to_draw(name, empty):
    empty.UpdatePipeline()
    v3 = P.view()
    d3 = simple.Show(empty, v3)
    d3.SetRepresentationType(P.REPRESENTATION)
    render(v3, name.replace(" ", "_"))
    check(d3.Representation == P.REPRESENTATION and P.mapper(d3).GetNumberOfCellsRendered() == 0,
          "%s (%d cells): nothing drawn" % (name, empty.GetDataInformation().GetNumberOfCells()))
    expect_no_error(name)


def empty_grid():
    source = simple.Tetrahedralize(Input=P.wavelet(11))
    nothing_to_draw("empty grid", simple.Threshold(Input=source, Scalars=["POINTS", "RTData"],
                                                   LowerThreshold=1e6, UpperThreshold=2e6))


# Triangles only (switching colours them by Normals, as for the stock Volume;
# coloured or not): nothing drawn, an error saying why.
def triangles(name, coloured):
    v5 = P.view()
    d5 = simple.Show(simple.Tetrahedralize(Input=simple.Sphere()), v5)
    if coloured:
        simple.ColorBy(d5, ("POINTS", "Normals", "X"))
    d5.SetRepresentationType(P.REPRESENTATION)
    render(v5, name.replace(" ", "_"))
    render(v5, name.replace(" ", "_"))
    check(P.mapper(d5).GetNumberOfCellsRendered() == 0, "%s: nothing drawn" % name)
    errors = messages.take()
    check(len(errors) == 1 and "no 3D cells" in errors[0],
          "%s: one error over two frames, saying there are no 3D cells (%d: %s)"
          % (name, len(errors), errors[0].strip().splitlines()[-1] if errors else ""))


def triangles_only():
    triangles("triangles only", False)


def coloured_triangles():
    triangles("coloured triangles", True)


# Polygonal data: not offered (as for the stock Volume representation).
def polygonal_data():
    d4 = simple.Show(simple.Sphere(), P.view())
    check(P.REPRESENTATION not in d4.Representation.Available, "not offered for polygonal data")


CASES = {"IntegrationMode": integration_mode, "PsiTableSize": psi_table_size,
         "OtherMapper": other_mapper, "NoScalars": no_scalars, "EmptyGrid": empty_grid,
         "TrianglesOnly": triangles_only, "ColouredTriangles": coloured_triangles,
         "PolygonalData": polygonal_data}
if case in CASES:
    CASES[case]()
else:
    print("no case %r; the cases: %s" % (case, " ".join(CASES)))
P.finish(checks)
