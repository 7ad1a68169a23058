# The ParaView plugin PartialPreIntegration: ParaView glue only (CMake + the
# server-manager XML). The representation class is the VTK module
# Representations/ParaView, built at the top level; here it is client-server
# wrapped and packed into the plugin.
#
# paraview_plugin_build() adds the directory that holds the plugin's
# paraview.plugin, so the plugin itself lives one level down, in
# PartialPreIntegration/ (its paraview.plugin links to the top-level file).
paraview_plugin_scan(
  PLUGIN_FILES            "${CMAKE_CURRENT_SOURCE_DIR}/PartialPreIntegration/paraview.plugin"
  PROVIDES_PLUGINS        ppi_plugins
  ENABLE_BY_DEFAULT       ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS              ${ppi_plugins})

# Where the plugin's .so is written (for build/env.sh's PV_PLUGIN_PATH and the
# tests): ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/<subdir>/<plugin>/<plugin>.so
set(PPI_PLUGIN_DIR "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${PARAVIEW_PLUGIN_SUBDIR}/PartialPreIntegration"
  PARENT_SCOPE)
