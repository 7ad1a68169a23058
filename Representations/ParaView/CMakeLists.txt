# The ParaView side of the project: the representation that puts
# vtkPartialPreIntegrationMapper into ParaView's unstructured-grid volume
# representation. Client-server wrapped by paraview_add_plugin (Plugin/).
vtk_module_add_module(PartialPreIntegration::vtkPartialPreIntegrationParaView
  CLASSES
    vtkPartialPreIntegrationRepresentation)
