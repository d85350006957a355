# The programs: ui/common (what the subcommands and the demo share), ui/render (the off-screen
# scene and the plots), ui/demo (the demo's steps), ui/cli (the flexnav program, one file a
# subcommand). Each folder links only those before it.
add_subdirectory(common)
if (FLEXNAV_WITH_VTK)
  add_subdirectory(render)
  add_subdirectory(demo)
endif ()
add_subdirectory(cli)
