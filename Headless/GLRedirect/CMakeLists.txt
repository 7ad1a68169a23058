# libppiGLRedirect: lets an OSMesa context serve a process whose GL entry
# points are GLVND's (see ppiGLRedirect.h). Executables that may use OSMesa
# link it FIRST (ppi_link_gl_redirect); it forwards to GLVND otherwise.
add_library(ppiGLRedirect SHARED ppiGLRedirect.cxx)
add_library(PartialPreIntegration::GLRedirect ALIAS ppiGLRedirect)
target_link_libraries(ppiGLRedirect PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(ppiGLRedirect PRIVATE ${ppi_warnings})
target_include_directories(ppiGLRedirect PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
set_target_properties(ppiGLRedirect PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS ppiGLRedirect EXPORT PartialPreIntegration LIBRARY DESTINATION lib)

# Links the redirect into target ahead of every other library (call it before
# any other target_link_libraries on target). --no-as-needed keeps it: the
# target references none of its symbols.
function (ppi_link_gl_redirect target)
  target_link_options(${target} PRIVATE "LINKER:--no-as-needed")
  target_link_libraries(${target} PRIVATE PartialPreIntegration::GLRedirect)
endfunction ()
