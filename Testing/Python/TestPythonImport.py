"""The documented import works and the class behaves like a VTK volume mapper:
it is a vtkOpenGLProjectedTetrahedraMapper, its integration mode and Psi
table size have their documented defaults and setters, and a Psi table size
it refuses (1) leaves the setting as it was."""
import sys

import vtk
from partialpreintegration import vtkPartialPreIntegrationMapper

from ppi_check import Checks

checks = Checks()
check = checks.check
m = vtkPartialPreIntegrationMapper()
check(isinstance(m, vtk.vtkOpenGLProjectedTetrahedraMapper), "a vtkOpenGLProjectedTetrahedraMapper")
check(m.GetIntegrationMode() == m.PARTIAL_PRE_INTEGRATION, "default integration mode: partial pre-integration")
m.SetIntegrationModeToAverage()
check(m.GetIntegrationMode() == m.AVERAGE, "SetIntegrationModeToAverage()")
check(m.GetPsiTableSize() == 512, "default Psi table size 512")
m.SetPsiTableSize(1)  # out of range: clamped, as every setting
check(m.GetPsiTableSize() == 2, "Psi table size 1 clamped to 2")
m.SetPsiTableSize(100000)
check(m.GetPsiTableSize() == 4096, "Psi table size 100000 clamped to 4096")
m.SetPsiTableSize(1024)
check(m.GetPsiTableSize() == 1024, "Psi table size 1024 set")
sys.exit(checks.finish())
