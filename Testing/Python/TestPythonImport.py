"""The documented import works and the class behaves like a VTK volume mapper."""
import vtk
from partialpreintegration import vtkPartialPreIntegrationMapper

m = vtkPartialPreIntegrationMapper()
assert isinstance(m, vtk.vtkOpenGLProjectedTetrahedraMapper)
assert m.GetIntegrationMode() == m.PARTIAL_PRE_INTEGRATION
m.SetIntegrationModeToAverage()
assert m.GetIntegrationMode() == m.AVERAGE
assert m.GetPsiTableSize() == 512
m.SetPsiTableSize(1)  # out of range: clamped, as every setting
assert m.GetPsiTableSize() == 2
m.SetPsiTableSize(100000)
assert m.GetPsiTableSize() == 4096
m.SetPsiTableSize(1024)
assert m.GetPsiTableSize() == 1024
print("import and settings OK")
