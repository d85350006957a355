# The VTK module (ParaView-agnostic) is built first, shared, so that the ParaView plugin and the
# flexnav programs use one copy of it; the plugin then only adds server-manager XML.
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES  FlexNav::VTK
  PROVIDES_MODULES flexnav_vtk_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES          ${flexnav_vtk_modules}
  INSTALL_HEADERS  OFF
  PACKAGE          FlexNavVTK)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  flexnav_plugins)
paraview_plugin_build(
  PLUGINS            ${flexnav_plugins}
  AUTOLOAD           ""
  INSTALL_HEADERS    OFF)
