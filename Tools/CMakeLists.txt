# ppi-render: the command-line renderer (headless by default).
add_executable(ppi-render
  ppi-render.cxx
  ppiRenderInput.cxx
  ppiRenderLog.cxx
  ppiRenderTransferFunction.cxx)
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
