add_subdirectory(Cxx)

# Python tests run with /usr/bin/python3 and the build's environment.
set(ppi_python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${PPI_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/Python"
  "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib")
function (ppi_add_python_test name script)
  add_test(NAME ${name} COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${script}" ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ppi_python_env}" LABELS "render;python")
endfunction ()
ppi_add_python_test(TestPythonImport TestPythonImport.py)
ppi_add_python_test(TestPythonImage TestPythonImage.py
  "${CMAKE_SOURCE_DIR}/Data/Baseline/TestPartialPreIntegrationImage.png" "${CMAKE_BINARY_DIR}/Testing/Temporary")

# ParaView plugin tests (pvpython, pvbatch, MPI, GUI).
if (PPI_WITH_PARAVIEW)
  add_subdirectory(ParaView)
endif ()
