# The VTK module: the mapper, the exact reference and their VTK glue. The
# VTK-free maths core (Core/) is a static library linked into it and into the
# tests.
set(shader_sources)
foreach (shader IN ITEMS ppiTetraVS ppiTetraGS ppiTetraFS ppiCompositeFS ppiPeelCompositeFS ppiListNodes ppiListResolveCS)
  vtk_encode_string(
    INPUT         "${PPI_SHADER_DIR}/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
endforeach ()

vtk_module_add_module(PartialPreIntegration::vtkPartialPreIntegration
  CLASSES
    vtkPartialPreIntegrationMapper
    vtkPartialPreIntegrationReference
  SOURCES
    ppiVTKIsosurfaces.cxx
    ppiVTKTransferFunction.cxx
    vtkPartialPreIntegrationMapperData.cxx
    vtkPartialPreIntegrationMapperInternals.cxx
    ${shader_sources}
  PRIVATE_HEADERS
    ppiGLFragmentLists.h
    ppiGLTextureBuffer.h
    ppiVTKIsosurfaces.h
    ppiVTKTransferFunction.h
    vtkPartialPreIntegrationMapperInternals.h)
vtk_module_link(PartialPreIntegration::vtkPartialPreIntegration PRIVATE PPICore)
vtk_module_include(PartialPreIntegration::vtkPartialPreIntegration
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
