# The headless render window: an EGL or OSMesa context for VTK without an X
# server. Its own module, so that the mapper and the ParaView plugin never link
# window code; ppi-render and the tests use it. libEGL and libOSMesa are loaded
# at run time (dlopen), never linked: ppiEGLContext and ppiOSMesaContext.
vtk_module_add_module(PartialPreIntegration::vtkPartialPreIntegrationHeadless
  CLASSES
    vtkPartialPreIntegrationHeadlessWindow
  SOURCES
    ppiEGLContext.cxx
    ppiOSMesaContext.cxx
  PRIVATE_HEADERS
    ppiEGLContext.h
    ppiOSMesaContext.h)
vtk_module_link(PartialPreIntegration::vtkPartialPreIntegrationHeadless PRIVATE ${CMAKE_DL_LIBS})
