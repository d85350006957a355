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

# The Properties panel's "?" shows each proxy's and property's <Documentation> from FlexNav.xml,
# which ParaView turns into Qt help (xmlpatterns, then qhelpgenerator from Qt5 Help; Debian:
# qtxmlpatterns5-dev-tools and qttools5-dev, which flexnav.sh installs). Without them the plugin
# builds as before, with ParaView's generic help.
find_program(FLEXNAV_XMLPATTERNS NAMES xmlpatterns-qt5 xmlpatterns)
find_package(Qt5 QUIET COMPONENTS Help)
set(FLEXNAV_PLUGIN_HELP OFF)
if (FLEXNAV_XMLPATTERNS AND TARGET Qt5::qhelpgenerator)
  execute_process(COMMAND "${FLEXNAV_XMLPATTERNS}" -version RESULT_VARIABLE xmlpatterns_failed OUTPUT_QUIET ERROR_QUIET)
  if (NOT xmlpatterns_failed)
    set(FLEXNAV_PLUGIN_HELP ON)
  endif ()
endif ()
if (NOT FLEXNAV_PLUGIN_HELP)
  message(WARNING "FlexNav plugin: no help in ParaView's Properties panel: xmlpatterns or Qt5 Help "
                  "is missing (Debian: qtxmlpatterns5-dev-tools qttools5-dev; ./flexnav.sh installs them)")
endif ()
set(FLEXNAV_PLUGIN_HELP "${FLEXNAV_PLUGIN_HELP}" PARENT_SCOPE)  # for the tests

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  flexnav_plugins)
paraview_plugin_build(
  PLUGINS            ${flexnav_plugins}
  AUTOLOAD           ""
  INSTALL_HEADERS    OFF)
