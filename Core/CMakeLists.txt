# VTK-free maths core: Psi, the exact segment integral, the table, the exact
# reference renderer and the depth sort.
add_library(PPICore STATIC
  ppiIsosurface.cxx
  ppiOverlap.cxx
  ppiPsi.cxx
  ppiReference.cxx
  ppiTransferFunction.cxx
  ppiSort.cxx
  ppiTetra.cxx)
target_include_directories(PPICore PUBLIC "$<BUILD_INTERFACE:${GLM_INCLUDE_DIR}>")
target_link_libraries(PPICore PUBLIC Threads::Threads)
target_compile_options(PPICore PRIVATE ${ppi_warnings})
set_target_properties(PPICore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PPICore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
install(TARGETS PPICore EXPORT PartialPreIntegration ARCHIVE DESTINATION lib)
