"""pvpython: the "Partial Pre-Integration" representation accepts what the stock
Volume representation accepts and tetrahedralizes it the same way (ParaView's
vtkVolumeRepresentationPreprocessor, inherited): for each input below, the
image and the number of cells drawn must equal those of the same input passed
through the Tetrahedralize filter first (composite inputs: MergeBlocks, then
Tetrahedralize, as the preprocessor merges the blocks before it
tetrahedralizes: 6 tetrahedra per hexahedron, not 5 as for a structured grid). Inputs: hexahedra, hexahedra mixed
with wedges, cell scalars, a multiblock of two unstructured grids, a structured
grid and a multiblock of structured grids (PLOT3D-like).
Usage: pvpython TestParaViewCellTypes.py PLUGIN.so TEMPDIR"""
import os
import sys

import ppi_paraview as P
from ppi_check import Checks
from ppi_paraview import S
from paraview import servermanager, simple
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, temp = sys.argv[1:3]
checks = Checks()
check = checks.check
P.load_plugin(plugin, globals())
messages = P.Messages()

# Half of the hexahedra split into two wedges each (a mixed grid).
WEDGES = """
import vtk
inp = self.GetInput()
out = self.GetOutput()
out.SetPoints(inp.GetPoints())
out.GetPointData().ShallowCopy(inp.GetPointData())
out.Allocate(2 * inp.GetNumberOfCells())
ids = vtk.vtkIdList()
for c in range(inp.GetNumberOfCells()):
    inp.GetCellPoints(c, ids)
    p = [ids.GetId(k) for k in range(8)]
    if c % 2:
        out.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, p)
    else:
        out.InsertNextCell(vtk.VTK_WEDGE, 6, [p[0], p[1], p[2], p[4], p[5], p[6]])
        out.InsertNextCell(vtk.VTK_WEDGE, 6, [p[0], p[2], p[3], p[4], p[6], p[7]])
"""


def structured(n=11, shift=0.0):
    grid = simple.ImageDatatoPointSet(Input=P.wavelet(n))
    if not shift:
        return grid
    moved = simple.Transform(Input=grid)
    moved.Transform.Translate = [shift, 0.0, 0.0]
    return moved


def hexahedra(n=11):
    return simple.CleantoGrid(Input=structured(n))


cases = {
    "hexahedra": (lambda: hexahedra(), ("POINTS", "RTData"), "vtkUnstructuredGrid", 12),
    "hexahedra+wedges": (lambda: simple.ProgrammableFilter(
        Input=hexahedra(), OutputDataSetType="vtkUnstructuredGrid", Script=WEDGES),
        ("POINTS", "RTData"), "vtkUnstructuredGrid", 13),
    "cell scalars": (lambda: simple.PointDatatoCellData(Input=hexahedra()),
                     ("CELLS", "RTData"), "vtkUnstructuredGrid", 12),
    "multiblock": (lambda: simple.GroupDatasets(Input=[hexahedra(), simple.Tetrahedralize(
        Input=structured(shift=12.0))]), ("POINTS", "RTData"), "vtkMultiBlockDataSet", 12),
    "structured": (lambda: structured(), ("POINTS", "RTData"), "vtkStructuredGrid", None),
    "multiblock of structured": (lambda: simple.GroupDatasets(
        Input=[structured(), structured(shift=12.0)]), ("POINTS", "RTData"),
        "vtkMultiBlockDataSet", None),
}

def run_case(name, make, array, data_type, cell_type):
    source = make()
    source.UpdatePipeline()
    info = source.GetDataInformation()
    composite = info.DataInformation.IsCompositeDataSet()
    kind = info.DataInformation.GetCompositeDataClassName() if composite else info.GetDataClassName()
    check(kind == data_type, "%s: input is a %s" % (name, kind))
    if cell_type is not None:
        leaf = servermanager.Fetch(source)
        if leaf.IsA("vtkMultiBlockDataSet"):
            leaf = leaf.GetBlock(0)
        check(leaf.GetCellType(0) == cell_type and leaf.IsHomogeneous() == (cell_type == 12),
              "%s: first cell type %d, homogeneous %s" % (name, leaf.GetCellType(0),
                                                         bool(leaf.IsHomogeneous())))
    results = []
    reference = simple.Tetrahedralize(Input=simple.MergeBlocks(Input=source) if composite else source)
    for label, shown in (("as is", source), ("tetrahedralized", reference)):
        v = P.view()
        display = P.show(shown, v, array)
        png = os.path.join(temp, "TestParaViewCellTypes-%s-%s.png" % (
            name.replace(" ", "_").replace("+", "_"), label.replace(" ", "_")))
        image = P.screenshot(v, png)
        results.append((P.mapper(display).GetNumberOfCellsRendered(), image, png))
        simple.Delete(display)
        simple.Delete(v)
    (cells, image, png), (tet_cells, _, tet_png) = results
    check(cells > 0 and cells == tet_cells,
          "%s: cells drawn %d, after Tetrahedralize %d" % (name, cells, tet_cells))
    rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
    covered = float((rgb.max(axis=1) > 10).mean())
    check(covered > 0.05, "%s: the volume covers %.0f%% of the image" % (name, 100 * covered))
    error = S.compare_with_baseline(image, tet_png)
    check(error <= S.IMAGE_THRESHOLD, "%s: image error %g against the tetrahedralized input's"
          % (name, error))
    errors = messages.take()
    check(not errors, "%s: no VTK errors (%d: %s)" % (name, len(errors), errors[:2]))


# (in a function: the programmable filter's script runs in this module's namespace)
for name, case in cases.items():
    run_case(name, *case)
P.finish(checks)
