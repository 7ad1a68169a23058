# The ParaView plugin PartialPreIntegration: ParaView glue only (this file,
# paraview.plugin and the server-manager XML). Added by paraview_plugin_build()
# in the top-level CMakeLists.txt. The representation class is the VTK module
# Representations/ParaView, built at the top level: MODULES only asks for its
# client-server wrapping. INITIALIZERS: when the plugin loads (in any process),
# switching a display to "Partial Pre-Integration" starts picking an array as
# switching to "Volume" does (vtkPartialPreIntegrationAutoColoring).
paraview_add_plugin(PartialPreIntegration
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION           "${PROJECT_VERSION}"
  XML_DOCUMENTATION OFF
  MODULES           PartialPreIntegration::vtkPartialPreIntegrationParaView
  SERVER_MANAGER_XML PartialPreIntegration.xml
  INITIALIZERS      vtkPartialPreIntegrationAutoColoring::Install
  EXTRA_INCLUDES    vtkPartialPreIntegrationAutoColoring.h)
