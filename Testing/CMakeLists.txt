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
# Dependent components (2: colour and opacity; 4: RGBA) on VTK's
# TestProjectedTetrahedraVectorComponent scene; writes ours | exact PNGs
ppi_add_python_test(TestDependentComponents TestDependentComponents.py
  "${CMAKE_BINARY_DIR}/Testing/Temporary")
# One behaviour per test: Python/<name>.py, no arguments.
foreach (name IN ITEMS
    TestSplitNarrowOpacityPeak TestOpacityOneBothConventions TestConstantAttenuation
    TestCellScalars TestSmoothColourMapKeyNodes TestUploadsOnlyWhatChanged
    TestVisibilityOrderReused TestTimeSeriesOneMapper TestChangesPickedUp
    TestSeveralVolumesInOneRenderer TestTranslucentSurfaceNotCut TestTranslucentPlanesInVolume TestCameraInside
    TestInteractiveImageSampleDistance TestImageSampleDistanceSettings
    TestInteractiveOpaqueGeometry TestFacePlaneRays TestScalarOffset TestVectorComponents
    TestManyLayers TestPiecesOrLoop)
  ppi_add_python_test(${name} ${name}.py)
endforeach ()
# The continuous transfer function in every colour space and scale, against a
# truth sampled from VTK's own evaluation: one ctest per case.
foreach (case IN ITEMS RGB HSV HSVWrap Lab CIEDE2000 Diverging Step ColourMidpointSharpness
    OpacityMidpointSharpness SharpnessOne OpacityLogScale Discretized RangeColours
    RangeColoursInsideNodes)
  ppi_add_python_test(TestColourSpaces.${case} TestColourSpaces.py ${case})
  set_tests_properties(TestColourSpaces.${case} PROPERTIES TIMEOUT 600)
endforeach ()
# make bench-quick: the facts that must always hold (never timings)
add_test(NAME BenchQuick COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Benchmarks/bench.py"
  --quick --no-scaling --frames 1 --out "${CMAKE_BINARY_DIR}/bench-quick")
set_tests_properties(BenchQuick PROPERTIES ENVIRONMENT "${ppi_python_env}" LABELS "render;python;bench")
# a thin shell folded onto itself, against the exact reference (one ctest per shell)
foreach (case IN ITEMS U S U-inverted S-inverted)
  ppi_add_python_test(TestFoldedShells.${case} TestFoldedShells.py ${case})
endforeach ()
# the per-pixel lists in four storage blocks (PPI_LIST_BLOCK: 60000 fragments each, so that
# the S shell's up to 216k listed fragments fill all four; a large image does on its own)
ppi_add_python_test(TestFoldedShells.S-inverted-blocks TestFoldedShells.py S-inverted)
set_property(TEST TestFoldedShells.S-inverted-blocks APPEND PROPERTY ENVIRONMENT "PPI_LIST_BLOCK=60000")
# ... and a real one, crushed with inverted cells
ppi_add_python_test(TestFoldedShells.can TestFoldedShells.py can "${PPI_DATA_DIR}/can.vtu")
ppi_add_python_test(TestFuzz TestFuzz.py 200)
# more seeds: every pixel within 1/1024 must hold on any seed, not one
foreach (seed IN ITEMS 99 31337 4242)
  ppi_add_python_test(TestFuzzSeed${seed} TestFuzz.py 200 ${seed})
endforeach ()
# cut cells never split: the fragment shader's loop over the nodes, as exact
ppi_add_python_test(TestFuzzLoop TestFuzz.py 200 9001 all - loop)
ppi_add_python_test(TestOpaqueSurfacesCutVolume TestOpaqueSurfacesCutVolume.py
  "${CMAKE_BINARY_DIR}/Testing/Temporary")
# isosurfaces inside the volume (they write their pictures to Testing/Temporary)
foreach (name IN ITEMS TestIsosurfacesTranslucent TestIsosurfaceBlendMode TestIsosurfaceLighting)
  ppi_add_python_test(${name} ${name}.py "${CMAKE_BINARY_DIR}/Testing/Temporary")
endforeach ()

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

# ppi-render on real data (${PPI_DATA_DIR}) with DISPLAY removed (glx, the
# reference, keeps it): sane PNGs, identical across contexts; and its errors.
set(ppi_render_test "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPPIRender.py")
set(ppi_render_out "${CMAKE_BINARY_DIR}/Testing/Temporary/ppi-render")
set(ppi_tf_dir "${CMAKE_SOURCE_DIR}/Data/TransferFunctions")
function (ppi_add_render_test name contexts)
  add_test(NAME ${name} COMMAND "${Python3_EXECUTABLE}" "${ppi_render_test}" image
    $<TARGET_FILE:ppi-render> "${ppi_render_out}" ${name} ${contexts} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ppi_python_env}"
    LABELS "render;headless;ppi-render")
endfunction ()
ppi_add_render_test(TestPPIRenderBluntFin egl,osmesa,glx
  "${PPI_DATA_DIR}/bluntfinxyz.bin" "${PPI_DATA_DIR}/bluntfinq.bin" --tf "${ppi_tf_dir}/bluntfin.json"
  --size 256x192 --frames 1 --azimuth 30 --elevation 30 --zoom 1.2)
ppi_add_render_test(TestPPIRenderSPX egl,osmesa
  "${PPI_DATA_DIR}/spx.inp" --tf "${ppi_tf_dir}/spx.json" --size 256x256 --frames 1
  --azimuth 30 --elevation 20)
ppi_add_render_test(TestPPIRenderVTU auto "${PPI_DATA_DIR}/can.vtu" --size 160 --frames 0
  --azimuth 30 --elevation 20)
ppi_add_render_test(TestPPIRenderLegacyVTK auto "${PPI_DATA_DIR}/tetraMesh.vtk" --size 160
  --frames 0 --preset viridis)
ppi_add_render_test(TestPPIRenderExodus auto "${PPI_DATA_DIR}/disk_out_ref.ex2" --array Temp
  --size 160 --frames 0 --elevation 60 --preset hot)
# ParaView's presets (embedded in ppi-render when the build has ParaView): one
# by name on real data, and, exactly, one by name and files exported from
# ParaView's Color Map Editor (as they are, and rescaled by --tf-range)
if (PPI_WITH_PARAVIEW)
  ppi_add_render_test(TestPPIRenderParaViewPreset auto "${PPI_DATA_DIR}/disk_out_ref.ex2"
    --array Temp --size 160 --frames 0 --elevation 60 --preset "Black-Body Radiation")
  function (ppi_add_render_exact_test name)
    add_test(NAME ${name} COMMAND "${Python3_EXECUTABLE}" "${ppi_render_test}" exact
      $<TARGET_FILE:ppi-render> "${ppi_render_out}" ${name} "${PPI_PARAVIEW_PRESETS_JSON}" ${ARGN})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ppi_python_env}"
      LABELS "render;headless;ppi-render")
  endfunction ()
  ppi_add_render_exact_test(TestPPIRenderParaViewPresetExact --preset "Cool to Warm" --array s
    --unit-distance 0.3)
  ppi_add_render_exact_test(TestPPIRenderParaViewExportExact
    --tf "${ppi_tf_dir}/paraview-lab-log-export.json" --array s10 --unit-distance 0.3)
  ppi_add_render_exact_test(TestPPIRenderParaViewExportRescaledExact
    --tf "${ppi_tf_dir}/paraview-lab-log-export.json" --tf-range 0.4,0.9 --array s
    --unit-distance 0.3)
endif ()
add_test(NAME TestPPIRenderErrors COMMAND "${Python3_EXECUTABLE}" "${ppi_render_test}" errors
  $<TARGET_FILE:ppi-render> "${ppi_render_out}/errors" "${PPI_DATA_DIR}")
set_tests_properties(TestPPIRenderErrors PROPERTIES ENVIRONMENT "${ppi_python_env}"
  LABELS "headless;ppi-render")
add_test(NAME TestPPIRenderHelp COMMAND "${Python3_EXECUTABLE}" "${ppi_render_test}" help
  $<TARGET_FILE:ppi-render> "${ppi_render_out}/help")
set_tests_properties(TestPPIRenderHelp PROPERTIES ENVIRONMENT "${ppi_python_env}"
  LABELS "headless;ppi-render")

# libppiGLRedirect must forward every GL function the binaries call directly.
add_test(NAME TestGLRedirectCoverage COMMAND "${Python3_EXECUTABLE}"
  "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestGLRedirectCoverage.py"
  $<TARGET_FILE:PartialPreIntegration::GLRedirect> $<TARGET_FILE:ppi-render>
  $<TARGET_FILE:PPIRenderTests> $<TARGET_FILE:ppiRenderPLOT3D> $<TARGET_FILE:ppiRenderExodus>)
set_tests_properties(TestGLRedirectCoverage PROPERTIES LABELS "headless")

# ParaView plugin tests (pvpython, pvbatch, MPI, GUI).
if (PPI_WITH_PARAVIEW)
  add_subdirectory(ParaView)
endif ()
