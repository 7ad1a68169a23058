cmake_minimum_required(VERSION 3.13)

project(PartialPreIntegration VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(PPI_WITH_PARAVIEW "Build against ParaView (plugin + representation); OFF: VTK only" ON)
option(PPI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(PPI_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Real datasets (../shared/data)")
set(PPI_PSI_DIR "${CMAKE_SOURCE_DIR}/../shared/psi" CACHE PATH "Psi test vectors (../shared/psi)")
set(PPI_SHADER_DIR "${CMAKE_SOURCE_DIR}/Shaders")
set(BUILD_SHARED_LIBS ON)

if (PPI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

# Python must come before ParaView/VTK (VTK::Python needs Python3::Module).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
if (PPI_WITH_PARAVIEW)
  find_package(ParaView REQUIRED COMPONENTS RemotingViews)
elseif (NOT VTK_DIR AND EXISTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk")
  # the VTK-only build: ParaView's bundled VTK 9.2 (Debian 12)
  set(VTK_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk" CACHE PATH "VTK config")
endif ()
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonMath RenderingCore RenderingVolume RenderingVolumeOpenGL2
  RenderingOpenGL2 RenderingUI InteractionStyle TestingRendering IOXML IOLegacy FiltersCore
  FiltersGeneral glew Python WrappingPythonCore
  IOGeometry IOImage IOParallel jsoncpp vtksys) # this line: ppi-render
find_package(Threads REQUIRED)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(ppi_warnings -Wall -Wextra)

# Core/: the VTK-free maths core (PPICore), used by everything below.
add_subdirectory(Core)

# GL redirect for OSMesa contexts in a GLVND process (headless rendering).
add_subdirectory(Headless/GLRedirect)

# The VTK modules and their Python package `partialpreintegration`: the mapper
# (Representations/) and the headless window (Headless/, used by ppi-render and
# the tests; the mapper and the plugin do not link it).
set(ppi_module_files
  "${CMAKE_SOURCE_DIR}/Representations/vtk.module"
  "${CMAKE_SOURCE_DIR}/Headless/vtk.module")
set(ppi_requested_modules
  PartialPreIntegration::vtkPartialPreIntegration
  PartialPreIntegration::vtkPartialPreIntegrationHeadless)
if (PPI_WITH_PARAVIEW)
  # The ParaView representation (client-server wrapped by Plugin/).
  list(APPEND ppi_module_files "${CMAKE_SOURCE_DIR}/Representations/ParaView/vtk.module")
  list(APPEND ppi_requested_modules PartialPreIntegration::vtkPartialPreIntegrationParaView)
endif ()
vtk_module_scan(
  MODULE_FILES     ${ppi_module_files}
  REQUEST_MODULES  ${ppi_requested_modules}
  PROVIDES_MODULES ppi_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES             ${ppi_modules}
  INSTALL_EXPORT      PartialPreIntegration
  HEADERS_DESTINATION "include/partialpreintegration"
  CMAKE_DESTINATION   "lib/cmake/partialpreintegration"
  LICENSE_DESTINATION "share/doc/partialpreintegration"
  VERSION             "${PROJECT_VERSION}")
target_compile_options(vtkPartialPreIntegration PRIVATE ${ppi_warnings})
target_compile_options(vtkPartialPreIntegrationHeadless PRIVATE ${ppi_warnings})
if (PPI_WITH_PARAVIEW)
  target_compile_options(vtkPartialPreIntegrationParaView PRIVATE ${ppi_warnings})
endif ()

set(PPI_PYTHON_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
vtk_module_wrap_python(
  MODULES            PartialPreIntegration::vtkPartialPreIntegration
                     PartialPreIntegration::vtkPartialPreIntegrationHeadless
  PYTHON_PACKAGE     partialpreintegration
  MODULE_DESTINATION "${PPI_PYTHON_DIR}"
  LIBRARY_DESTINATION lib
  BUILD_STATIC       OFF
  INSTALL_HEADERS    OFF
  TARGET             PartialPreIntegration::Python)
file(WRITE "${CMAKE_BINARY_DIR}/${PPI_PYTHON_DIR}/partialpreintegration/__init__.py"
  "\"\"\"Partial pre-integration volume rendering for tetrahedral grids.\"\"\"\n"
  "from .vtkPartialPreIntegration import *  # noqa: F401,F403\n"
  "from .vtkPartialPreIntegrationHeadless import *  # noqa: F401,F403\n")
install(FILES "${CMAKE_BINARY_DIR}/${PPI_PYTHON_DIR}/partialpreintegration/__init__.py"
  DESTINATION "${PPI_PYTHON_DIR}/partialpreintegration")

if (PPI_WITH_PARAVIEW)
  # The plugin lives in Plugin/ (its paraview.plugin; the top-level one links
  # to it); paraview_plugin_build() adds that directory.
  paraview_plugin_scan(
    PLUGIN_FILES            "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS        ppi_plugins
    ENABLE_BY_DEFAULT       ON
    HIDE_PLUGINS_FROM_CACHE ON)
  # Installed where Debian's ParaView keeps its plugins (multiarch libdir):
  # <libdir>/paraview-5.11/plugins/PartialPreIntegration/, with the two VTK
  # modules it needs beside it (RUNPATH $ORIGIN), as component "plugin"
  # (make package: a .deb of that component).
  if (CMAKE_LIBRARY_ARCHITECTURE)
    set(ppi_plugin_libdir "lib/${CMAKE_LIBRARY_ARCHITECTURE}")
  else ()
    set(ppi_plugin_libdir "${CMAKE_INSTALL_LIBDIR}")
  endif ()
  set(ppi_plugin_install_dir "${ppi_plugin_libdir}/${PARAVIEW_PLUGIN_SUBDIR}/PartialPreIntegration")
  paraview_plugin_build(
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${ppi_plugin_libdir}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS_COMPONENT    plugin
    PLUGINS              ${ppi_plugins})
  install(TARGETS vtkPartialPreIntegration vtkPartialPreIntegrationParaView
    LIBRARY DESTINATION "${ppi_plugin_install_dir}" COMPONENT plugin NAMELINK_SKIP)
  set_target_properties(vtkPartialPreIntegration vtkPartialPreIntegrationParaView PartialPreIntegration
    PROPERTIES INSTALL_RPATH "$ORIGIN")
  # Where the plugin's .so is written (build/env.sh's PV_PLUGIN_PATH, the tests):
  # ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/<subdir>/<plugin>/<plugin>.so
  set(PPI_PLUGIN_DIR
    "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${PARAVIEW_PLUGIN_SUBDIR}/PartialPreIntegration")
endif ()

# make package: paraview-partialpreintegration_<version>_<arch>.deb with the
# plugin component (Debian 12's ParaView 5.11).
if (PPI_WITH_PARAVIEW)
  set(CPACK_GENERATOR "DEB")
  set(CPACK_PACKAGE_NAME "paraview-partialpreintegration")
  set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Partial pre-integration volume representation for ParaView (tetrahedral grids)")
  set(CPACK_PACKAGE_CONTACT "The Partial Pre-Integration authors <noreply@localhost>")
  set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
  set(CPACK_DEB_COMPONENT_INSTALL ON)
  set(CPACK_COMPONENTS_ALL plugin)
  set(CPACK_DEBIAN_PLUGIN_PACKAGE_NAME "paraview-partialpreintegration")
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION "science")
  # Depends: what dpkg-shlibdeps finds (paraview at the exact upstream version
  # it was built against, GLEW, the C++ runtime)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
  include(CPack)
endif ()

# ppi-render, the command-line renderer.
add_subdirectory(Tools)

# The benchmarks and the demo (not tests).
add_subdirectory(Benchmarks)

# build/env.sh: source it to use the build from Python, pvpython and ParaView.
configure_file("${CMAKE_SOURCE_DIR}/Testing/env.sh.in" "${CMAKE_BINARY_DIR}/env.sh" @ONLY)

include(CTest)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
