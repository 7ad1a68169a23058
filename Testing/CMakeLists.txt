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

# The same baseline from Python under the headless contexts, no X display
# (Python loads VTK privately, so OSMesa needs the GL redirect preloaded).
foreach (context IN ITEMS egl osmesa)
  set(preload "")
  if (context STREQUAL "osmesa")
    set(preload "LD_PRELOAD=$<TARGET_FILE:PartialPreIntegration::GLRedirect>")
  endif ()
  add_test(NAME TestPythonImage-${context}
    COMMAND "${PPI_ENV_EXECUTABLE}" -u DISPLAY -u WAYLAND_DISPLAY -u XAUTHORITY
      PPI_CONTEXT=${context} ${preload} ${ppi_python_env}
      "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonImage.py"
      "${CMAKE_SOURCE_DIR}/Data/Baseline/TestPartialPreIntegrationImage.png"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/${context}")
  set_tests_properties(TestPythonImage-${context} PROPERTIES LABELS "render;python;headless;${context}")
endforeach ()
