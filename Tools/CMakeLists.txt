# ppi-render: the command-line renderer (headless by default).
add_executable(ppi-render
  ppi-render.cxx
  ppiRenderInput.cxx
  ppiRenderLog.cxx
  ppiRenderTransferFunction.cxx)
ppi_link_gl_redirect(ppi-render) # first: lets --context osmesa work
target_link_libraries(ppi-render PRIVATE
  PartialPreIntegration::vtkPartialPreIntegration
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::IOGeometry
  VTK::IOImage VTK::IOLegacy VTK::IOParallel VTK::IOXML VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::jsoncpp VTK::vtksys)
# VTK::IOExodus's CMake interface (VTK::exodusII -> VTK::netcdf -> hdf5::hdf5)
# wants the NetCDF and HDF5 development packages; the reader only needs its
# library, so link the file (its own dependencies come with it).
target_link_libraries(ppi-render PRIVATE "$<TARGET_FILE:VTK::IOExodus>")
target_compile_options(ppi-render PRIVATE ${ppi_warnings})
vtk_module_autoinit(TARGETS ppi-render MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# Installed next to the libraries it needs (RPATH $ORIGIN/../lib).
set_target_properties(ppi-render PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ppi-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
