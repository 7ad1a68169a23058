# The ParaView side of the project: the representation that puts
# vtkPartialPreIntegrationMapper into ParaView's unstructured-grid volume
# representation. Client-server wrapped by paraview_add_plugin (Plugin/);
# vtkPartialPreIntegrationAutoColoring is called by the plugin when it loads
# (Plugin/CMakeLists.txt, INITIALIZERS) and is not wrapped.
vtk_module_add_module(PartialPreIntegration::vtkPartialPreIntegrationParaView
  CLASSES
    vtkPartialPreIntegrationRepresentation
  NOWRAP_CLASSES
    vtkPartialPreIntegrationAutoColoring)
