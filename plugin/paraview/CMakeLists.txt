# FLEXNAV_PLUGIN_HELP: see ../CMakeLists.txt.
paraview_add_plugin(FlexNav
  VERSION "${PROJECT_VERSION}"
  MODULES FlexNav::VTK
  SERVER_MANAGER_XML FlexNav.xml
  XML_DOCUMENTATION "${FLEXNAV_PLUGIN_HELP}")
if (FLEXNAV_PLUGIN_HELP)
  # ParaView 5.11's help rules name no FlexNav.xml (they depend on an unset variable): without
  # these the help stays as first built.
  set(help "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
  add_custom_command(OUTPUT "${help}/FlexNav_doc.xslt" APPEND DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/FlexNav.xml")
  add_custom_command(OUTPUT "${help}/FlexNav.qch" APPEND DEPENDS "${help}/FlexNav_doc.xslt")
endif ()
