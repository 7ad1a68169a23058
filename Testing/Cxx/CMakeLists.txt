# VTK-free core test
add_executable(TestPsiCore TestPsiCore.cxx)
target_link_libraries(TestPsiCore PRIVATE PPICore)
target_compile_options(TestPsiCore PRIVATE ${ppi_warnings})
add_test(NAME TestPsiCore
  COMMAND TestPsiCore "${PPI_PSI_DIR}/psi_vectors.csv" "${PPI_PSI_DIR}/segment_vectors.csv")
set_tests_properties(TestPsiCore PROPERTIES LABELS "core")

add_executable(TestReferenceQuadrature TestReferenceQuadrature.cxx)
target_link_libraries(TestReferenceQuadrature PRIVATE PPICore)
target_compile_options(TestReferenceQuadrature PRIVATE ${ppi_warnings})
add_test(NAME TestReferenceQuadrature COMMAND TestReferenceQuadrature)
set_tests_properties(TestReferenceQuadrature PROPERTIES LABELS "core")

add_executable(TestPieceOrder TestPieceOrder.cxx)
target_link_libraries(TestPieceOrder PRIVATE PPICore)
target_compile_options(TestPieceOrder PRIVATE ${ppi_warnings})
add_test(NAME TestPieceOrder COMMAND TestPieceOrder)
set_tests_properties(TestPieceOrder PROPERTIES LABELS "core")

add_executable(TestParallelPasses TestParallelPasses.cxx)
target_link_libraries(TestParallelPasses PRIVATE PPICore)
target_compile_options(TestParallelPasses PRIVATE ${ppi_warnings})
add_test(NAME TestParallelPasses COMMAND TestParallelPasses)
set_tests_properties(TestParallelPasses PROPERTIES LABELS "core")

add_executable(TestOverlap TestOverlap.cxx)
target_link_libraries(TestOverlap PRIVATE PPICore)
target_compile_options(TestOverlap PRIVATE ${ppi_warnings})
add_test(NAME TestOverlap COMMAND TestOverlap)
set_tests_properties(TestOverlap PROPERTIES LABELS "core")

# Rendering tests: one driver, one ctest each (need an OpenGL context: xvfb-run).
set(ppi_render_tests
  TestSingleTetrahedron.cxx
  TestIsosurfaceSingleTetrahedron.cxx
  TestPartialPreIntegrationImage.cxx
  TestBaselineRejectsWrongImages.cxx
  TestBadInput.cxx)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
create_test_sourcelist(ppi_render_sources PPIRenderTests.cxx ${ppi_render_tests})
add_executable(PPIRenderTests ${ppi_render_sources})
ppi_link_gl_redirect(PPIRenderTests) # first: lets PPI_CONTEXT=osmesa work
target_link_libraries(PPIRenderTests PRIVATE
  PartialPreIntegration::vtkPartialPreIntegration
  PartialPreIntegration::vtkPartialPreIntegrationHeadless
  VTK::FiltersGeneral VTK::ImagingCore VTK::ImagingSources VTK::IOImage VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::TestingRendering VTK::InteractionStyle VTK::RenderingUI VTK::glew
  OpenGL::OpenGL)
target_compile_options(PPIRenderTests PRIVATE ${ppi_warnings})
vtk_module_autoinit(TARGETS PPIRenderTests MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingUI)
set(ppi_baseline_dir "${CMAKE_SOURCE_DIR}/Data/Baseline")
# The ctests: one per test function, but TestBadInput runs one case per ctest,
# TestBadInput.<Case> (the names of its Cases table), the case its first argument.
set(ppi_bad_input_cases
  EmptyGrid NoScalars MissingNamedArray NonFiniteScalars DegenerateCells Hexahedra
  LargeOffsetTinyCells ZeroUnitDistance EmptyOpacityFunction OneNodeTransferFunctions
  WindowResize TwoWindows ReleaseGraphicsResources IsosurfaceOutOfRange IsosurfaceNaN
  IsosurfaceCellScalars DependentComponents)
set(ppi_render_test_names "")
foreach (test IN LISTS ppi_render_tests)
  get_filename_component(name "${test}" NAME_WE)
  if (name STREQUAL "TestBadInput")
    list(TRANSFORM ppi_bad_input_cases PREPEND "${name}." OUTPUT_VARIABLE cases)
    list(APPEND ppi_render_test_names ${cases})
  else ()
    list(APPEND ppi_render_test_names ${name})
  endif ()
endforeach ()
foreach (name IN LISTS ppi_render_test_names)
  string(REPLACE "." ";" args "${name}") # TestBadInput.Case -> TestBadInput Case
  list(GET args 0 function)
  add_test(NAME ${name}
    COMMAND PPIRenderTests ${args} -B "${ppi_baseline_dir}" -V "${ppi_baseline_dir}/${function}.png"
      -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(${name} PROPERTIES LABELS "render")
endforeach ()

# The same tests under each headless context, with no X display: -egl (EGL
# device platform or Mesa surfaceless), -osmesa. They must match the same
# baselines; a context that cannot be made fails the test.
find_program(PPI_ENV_EXECUTABLE env)
if (NOT PPI_ENV_EXECUTABLE)
  set(PPI_ENV_EXECUTABLE env)
endif ()
foreach (context IN ITEMS egl osmesa)
  foreach (name IN LISTS ppi_render_test_names)
    string(REPLACE "." ";" args "${name}")
    list(GET args 0 function)
    add_test(NAME ${name}-${context}
      COMMAND "${PPI_ENV_EXECUTABLE}" -u DISPLAY -u WAYLAND_DISPLAY -u XAUTHORITY PPI_CONTEXT=${context}
        $<TARGET_FILE:PPIRenderTests> ${args} -B "${ppi_baseline_dir}" -V "${ppi_baseline_dir}/${function}.png"
        -T "${CMAKE_BINARY_DIR}/Testing/Temporary/${context}")
    set_tests_properties(${name}-${context} PROPERTIES LABELS "render;headless;${context}")
  endforeach ()
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/${context}")
endforeach ()
