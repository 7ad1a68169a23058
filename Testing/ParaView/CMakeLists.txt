# ParaView tests (label "paraview"): the plugin in pvpython, pvbatch (serial and
# 2 MPI ranks) and the GUI. They load the plugin from the build tree and use the
# Python package and helpers from the build and source trees.
find_program(PPI_PVPYTHON pvpython REQUIRED)
find_program(PPI_PVBATCH pvbatch REQUIRED)
find_program(PPI_PARAVIEW paraview)
find_program(PPI_MPIEXEC NAMES mpiexec mpirun)
find_program(PPI_PVSERVER pvserver)

set(ppi_pv_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(ppi_pv_temp "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(ppi_pv_baselines "${CMAKE_SOURCE_DIR}/Data/Baseline")
set(ppi_pv_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${PPI_PYTHON_DIR}:${CMAKE_SOURCE_DIR}/Testing/Python:${ppi_pv_dir}"
  "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib"
  # the tests load the plugin themselves; an inherited path would load it twice
  "PV_PLUGIN_PATH="
  "PPI_PVPYTHON=${PPI_PVPYTHON}"
  "PPI_PVBATCH=${PPI_PVBATCH}"
  "PPI_PARAVIEW=${PPI_PARAVIEW}"
  "PPI_MPIEXEC=${PPI_MPIEXEC}"
  "PPI_PVSERVER=${PPI_PVSERVER}"
  "PPI_PLUGIN=$<TARGET_FILE:PartialPreIntegration>")

# ppi_add_paraview_test(NAME RUNNER SCRIPT ARGS...): RUNNER is pvpython or
# /usr/bin/python3 (drivers that start pvbatch, mpiexec or paraview).
function (ppi_add_paraview_test name runner script)
  add_test(NAME ${name} COMMAND "${runner}" "${ppi_pv_dir}/${script}" ${ARGN})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${ppi_pv_env}"
    LABELS "render;paraview"
    TIMEOUT 120)
endfunction ()

ppi_add_paraview_test(TestParaViewImage "${PPI_PVPYTHON}" TestParaViewImage.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_baselines}/TestParaViewImage.png" "${ppi_pv_temp}")
ppi_add_paraview_test(TestParaViewSettings "${PPI_PVPYTHON}" TestParaViewSettings.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_baselines}/TestParaViewImage.png" "${ppi_pv_temp}")

if (PPI_MPIEXEC)
  ppi_add_paraview_test(TestParaViewMPI "${Python3_EXECUTABLE}" TestParaViewMPI.py "${ppi_pv_temp}")
  set_tests_properties(TestParaViewMPI PROPERTIES PROCESSORS 2)
  # four ranks (oversubscribed on small machines), the stock Volume representation in the same run
  ppi_add_paraview_test(TestParaViewMPI4 "${Python3_EXECUTABLE}" TestParaViewMPI.py "${ppi_pv_temp}"
    4 --with-volume)
  set_tests_properties(TestParaViewMPI4 PROPERTIES PROCESSORS 2 TIMEOUT 300)
  # Use Separate Opacity Array: 2 ranks against serial, the stock Volume representation beside
  ppi_add_paraview_test(TestParaViewMPISeparateOpacity "${Python3_EXECUTABLE}" TestParaViewMPI.py
    "${ppi_pv_temp}" 2 --with-volume --separate-opacity)
  set_tests_properties(TestParaViewMPISeparateOpacity PROPERTIES PROCESSORS 2 TIMEOUT 300)
  ppi_add_paraview_test(TestParaViewMPITranslucentSlice "${Python3_EXECUTABLE}" TestParaViewMPI.py
    "${ppi_pv_temp}" 2 --translucent-slice)
  set_tests_properties(TestParaViewMPITranslucentSlice PROPERTIES PROCESSORS 2 TIMEOUT 300)
endif ()

if (PPI_PARAVIEW)
  ppi_add_paraview_test(TestParaViewGUI "${Python3_EXECUTABLE}" TestParaViewGUI.py
    "${ppi_pv_baselines}/TestParaViewImage.png" "${ppi_pv_temp}")
endif ()

ppi_add_paraview_test(TestParaViewState "${PPI_PVPYTHON}" TestParaViewState.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}")

ppi_add_paraview_test(TestParaViewCellTypes "${PPI_PVPYTHON}" TestParaViewCellTypes.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}")

ppi_add_paraview_test(TestParaViewDeformedMesh "${PPI_PVPYTHON}" TestParaViewDeformedMesh.py
  "$<TARGET_FILE:PartialPreIntegration>" "${PPI_DATA_DIR}" "${ppi_pv_temp}")

# one case per ctest (the cases of TestParaViewBadInput.py)
foreach (case IN ITEMS IntegrationMode PsiTableSize OtherMapper NoScalars EmptyGrid TrianglesOnly
    ColouredTriangles PolygonalData)
  ppi_add_paraview_test(TestParaViewBadInput.${case} "${PPI_PVPYTHON}" TestParaViewBadInput.py
    "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}" ${case})
endforeach ()

# Opaque geometry in a ParaView view hides and cuts the volume (the mapper
# reads the opaque depth), as with the stock Volume representation.
ppi_add_paraview_test(TestParaViewOpaqueGeometry "${PPI_PVPYTHON}" TestParaViewOpaqueGeometry.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}")
ppi_add_paraview_test(TestParaViewInteractiveLOD "${PPI_PVPYTHON}" TestParaViewInteractiveLOD.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}")

# make package: the .deb, unpacked into a temporary root, works with no build tree
find_program(PPI_DPKG_DEB dpkg-deb)
if (PPI_DPKG_DEB)
  ppi_add_paraview_test(TestDebianPackage "${Python3_EXECUTABLE}" TestDebianPackage.py
    "${CMAKE_BINARY_DIR}" "${ppi_pv_temp}" "${PPI_PVPYTHON}" "${ppi_pv_baselines}/TestParaViewImage.png")
  set_tests_properties(TestDebianPackage PROPERTIES TIMEOUT 400)
endif ()

# client-server: pvserver on 127.0.0.1 and pvpython connected to it
if (PPI_PVSERVER)
  ppi_add_paraview_test(TestParaViewClientServer "${Python3_EXECUTABLE}" TestParaViewClientServer.py
    "${ppi_pv_temp}")
  set_tests_properties(TestParaViewClientServer PROPERTIES TIMEOUT 400)
endif ()

# Isosurfaces in the volume, turned on from ParaView (IsosurfaceValues,
# IsosurfacesInVolume, Shade, BlendMode), against the exact reference.
ppi_add_paraview_test(TestParaViewIsosurfaces "${PPI_PVPYTHON}" TestParaViewIsosurfaces.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}")
# Use Separate Opacity Array, Multi Components Mapping, Map Scalars off
# (dependent components) against the exact reference; bad opacity arrays.
ppi_add_paraview_test(TestParaViewDependentComponents "${PPI_PVPYTHON}"
  TestParaViewDependentComponents.py "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}")
# Every colour-map preset ParaView ships, as its continuous function.
ppi_add_paraview_test(TestParaViewPresets "${PPI_PVPYTHON}" TestParaViewPresets.py
  "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}")
set_tests_properties(TestParaViewPresets PROPERTIES TIMEOUT 1200)

# Switching an uncoloured display to the representation picks an array, as a
# switch to "Volume" does (one case per ctest: TestParaViewAutoColor.py).
foreach (case IN ITEMS PointArray CellArray PropertySet KeepsColouring StateFile StateAsSaved)
  ppi_add_paraview_test(TestParaViewAutoColor.${case} "${PPI_PVPYTHON}" TestParaViewAutoColor.py
    "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}" ${case})
endforeach ()

# A problem that leaves the view without a volume is one message, once, that
# says what to do (one case per ctest: TestParaViewMessages.py). NoOpenGL runs
# with a driver that cannot build the mapper's shaders (ppiTestShaderlessDriver).
add_library(ppiTestShaderlessDriver SHARED ppiTestShaderlessDriver.c)
target_link_libraries(ppiTestShaderlessDriver PRIVATE ${CMAKE_DL_LIBS})
foreach (case IN ITEMS SolidColor NoArrays Component UnitDistance DependentComponents DepthPeeling
    NoOpenGL)
  ppi_add_paraview_test(TestParaViewMessages.${case} "${PPI_PVPYTHON}" TestParaViewMessages.py
    "$<TARGET_FILE:PartialPreIntegration>" "${ppi_pv_temp}" ${case})
endforeach ()
set_property(TEST TestParaViewMessages.NoOpenGL APPEND PROPERTY ENVIRONMENT
  "LD_PRELOAD=$<TARGET_FILE:ppiTestShaderlessDriver>")

# A user's first session in the GUI (event playback: toolbar, Color Map Editor,
# dialogs, Properties panel, VCR controls, Save/Load State), each step's
# screenshot against the exact reference (TestParaViewJourney.py, ppi_journey.py).
if (PPI_PARAVIEW)
  ppi_add_paraview_test(TestParaViewJourney "${Python3_EXECUTABLE}" TestParaViewJourney.py
    "${PPI_DATA_DIR}" "${ppi_pv_temp}")
  set_tests_properties(TestParaViewJourney PROPERTIES TIMEOUT 900)
endif ()
