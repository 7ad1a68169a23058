# Added by paraview_plugin_build() (../CMakeLists.txt). The module
# PartialPreIntegration::vtkPartialPreIntegrationParaView is already built at
# the top level: MODULES only asks for its client-server wrapping.
paraview_add_plugin(PartialPreIntegration
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION           "${PROJECT_VERSION}"
  XML_DOCUMENTATION OFF
  MODULES           PartialPreIntegration::vtkPartialPreIntegrationParaView
  SERVER_MANAGER_XML PartialPreIntegration.xml)
