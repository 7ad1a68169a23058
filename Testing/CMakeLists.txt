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
ppi_add_python_test(TestExactWhereNeeded TestExactWhereNeeded.py)
# make bench-quick: the facts that must always hold (never timings)
add_test(NAME BenchQuick COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/bench.py"
  --quick --no-scaling --frames 1 --out "${CMAKE_BINARY_DIR}/bench-quick")
set_tests_properties(BenchQuick PROPERTIES ENVIRONMENT "${ppi_python_env}" LABELS "render;python;bench")
ppi_add_python_test(TestFuzz TestFuzz.py 200)
ppi_add_python_test(TestOpaqueGeometry TestOpaqueGeometry.py "${CMAKE_BINARY_DIR}/Testing/Temporary")
ppi_add_python_test(TestCameraInside TestCameraInside.py)
ppi_add_python_test(TestChangingData TestChangingData.py)
