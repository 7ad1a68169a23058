# ppi-render: the command-line renderer (headless by default).
add_executable(ppi-render
  ppi-render.cxx
  ppiRenderInput.cxx
  ppiRenderLog.cxx
  ppiRenderOptions.cxx
  ppiRenderTransferFunction.cxx)

# ParaView's colour-map presets, embedded: ppi-render --preset takes their
# names without ParaView at run time (the render machine's pack has no data
# files). They are written at build time by the ParaView the build uses, so
# they are that version's, and not kept in the sources; a build without
# ParaView (PPI_WITH_PARAVIEW OFF) has ppi-render's own presets only.
if (PPI_WITH_PARAVIEW)
  find_program(PPI_PVPYTHON pvpython REQUIRED)
  set(PPI_PARAVIEW_PRESETS_JSON "${CMAKE_CURRENT_BINARY_DIR}/ParaViewPresets.json"
    CACHE INTERNAL "ParaView's presets, as ppi-render embeds them")
  add_custom_command(
    OUTPUT  "${PPI_PARAVIEW_PRESETS_JSON}"
    COMMAND "${CMAKE_COMMAND}" -E env --unset=PV_PLUGIN_PATH
            "${PPI_PVPYTHON}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/paraview-presets.py"
            "${PPI_PARAVIEW_PRESETS_JSON}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/paraview-presets.py"
    COMMENT "ParaView's colour-map presets for ppi-render")
  vtk_encode_string(
    INPUT         "${PPI_PARAVIEW_PRESETS_JSON}"
    NAME          ppiParaViewPresets
    HEADER_OUTPUT ppi_presets_header
    SOURCE_OUTPUT ppi_presets_source
    BINARY NUL_TERMINATE)
  target_sources(ppi-render PRIVATE "${ppi_presets_source}" "${ppi_presets_header}")
  target_include_directories(ppi-render PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  target_compile_definitions(ppi-render PRIVATE PPI_PARAVIEW_PRESETS)
endif ()
ppi_link_gl_redirect(ppi-render) # first: lets --context osmesa work
target_link_libraries(ppi-render PRIVATE
  PartialPreIntegration::vtkPartialPreIntegration
  PartialPreIntegration::vtkPartialPreIntegrationHeadless
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::IOGeometry
  VTK::IOImage VTK::IOLegacy VTK::IOXML VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::jsoncpp VTK::vtksys ${CMAKE_DL_LIBS})
target_compile_options(ppi-render PRIVATE ${ppi_warnings})
vtk_module_autoinit(TARGETS ppi-render MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# Readers whose VTK modules bring MPI (PLOT3D: IOParallel) or NetCDF/HDF5
# (Exodus: IOExodus) are modules ppi-render loads only for such files, so that
# the libraries a render machine needs stay few (docs/headless.md).
add_library(ppiRenderPLOT3D MODULE ppiRenderReaderPLOT3D.cxx)
target_link_libraries(ppiRenderPLOT3D PRIVATE VTK::CommonDataModel VTK::IOParallel)
add_library(ppiRenderExodus MODULE ppiRenderReaderExodus.cxx)
# VTK::IOExodus's CMake interface (VTK::exodusII -> VTK::netcdf -> hdf5::hdf5)
# wants the NetCDF and HDF5 development packages; the reader only needs its
# library, so link the file (its own dependencies come with it).
target_link_libraries(ppiRenderExodus PRIVATE VTK::CommonExecutionModel
  "$<TARGET_FILE:VTK::IOExodus>")
foreach (reader IN ITEMS ppiRenderPLOT3D ppiRenderExodus)
  target_compile_options(${reader} PRIVATE ${ppi_warnings})
  set_target_properties(${reader} PROPERTIES CXX_VISIBILITY_PRESET hidden)
  add_dependencies(ppi-render ${reader})
endforeach ()

# Installed next to the libraries it needs (RPATH $ORIGIN/../lib).
set_target_properties(ppi-render PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS ppi-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ppiRenderPLOT3D ppiRenderExodus LIBRARY DESTINATION lib)
