"""The documented import works and the class behaves like a VTK volume mapper."""
import vtk
from partialpreintegration import vtkPartialPreIntegrationMapper

m = vtkPartialPreIntegrationMapper()
assert isinstance(m, vtk.vtkOpenGLProjectedTetrahedraMapper)
assert m.GetIntegrationMode() == m.PARTIAL_PRE_INTEGRATION
m.SetIntegrationModeToAverage()
assert m.GetIntegrationMode() == m.AVERAGE
assert m.GetPsiTableSize() == 512
m.SetPsiTableSize(1)  # refused with an error, value kept
assert m.GetPsiTableSize() == 512
m.SetPsiTableSize(1024)
assert m.GetPsiTableSize() == 1024
print("import and settings OK")
