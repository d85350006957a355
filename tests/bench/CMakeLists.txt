# Every benchmark (not run by ctest): build/bin/flexnav_bench_*, each against its baseline in the same run.
find_package(benchmark REQUIRED)
add_executable(flexnav_bench bench_calibration.cpp)
target_link_libraries(flexnav_bench PRIVATE flexnav_sim flexnav_core benchmark::benchmark)
add_executable(flexnav_bench_csv bench_csv.cpp)
target_link_libraries(flexnav_bench_csv PRIVATE flexnav_io benchmark::benchmark)
add_executable(flexnav_bench_orientation bench_orientation.cpp)
target_link_libraries(flexnav_bench_orientation PRIVATE flexnav_io flexnav_sim flexnav_core benchmark::benchmark)
target_include_directories(flexnav_bench_orientation PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(flexnav_bench_orientation PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

add_executable(flexnav_bench_shape bench_shape.cpp)
target_link_libraries(flexnav_bench_shape PRIVATE flexnav_io flexnav_sim flexnav_core benchmark::benchmark)
target_include_directories(flexnav_bench_shape PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(flexnav_bench_shape PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
add_executable(flexnav_bench_loop_ceiling bench_loop_ceiling.cpp)
target_link_libraries(flexnav_bench_loop_ceiling PRIVATE flexnav_io flexnav_sim flexnav_core)
target_include_directories(flexnav_bench_loop_ceiling PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(flexnav_bench_loop_ceiling PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

if (FLEXNAV_WITH_VTK)
  # Mesh reading against vtkSTLReader (not run by ctest): build/bin/flexnav_bench_mesh.
  add_executable(flexnav_bench_mesh bench_mesh.cpp)
  target_link_libraries(flexnav_bench_mesh PRIVATE flexnav_io VTK::IOGeometry VTK::CommonDataModel benchmark::benchmark)
  target_include_directories(flexnav_bench_mesh PRIVATE "${PROJECT_SOURCE_DIR}")
  # Live latency (not run by ctest): build/bin/flexnav_bench_live [--sensors N --rate HZ --seconds S].
  add_executable(flexnav_bench_live bench_live.cpp)
  target_link_libraries(flexnav_bench_live PRIVATE FlexNav::VTK flexnav_io_sim flexnav_io flexnav_core VTK::CommonCore VTK::CommonDataModel)
  target_include_directories(flexnav_bench_live PRIVATE "${PROJECT_SOURCE_DIR}")
  # Render speed against a bare VTK render (not run by ctest): xvfb-run -a build/bin/flexnav_bench_render.
  add_executable(flexnav_bench_render bench_render.cpp)
  target_link_libraries(flexnav_bench_render PRIVATE flexnav_render benchmark::benchmark VTK::IOGeometry)
  target_compile_definitions(flexnav_bench_render PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  vtk_module_autoinit(TARGETS flexnav_bench_render MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
  # The replay video's encoders, .mp4 against .avi on the same rendered frames (not run by ctest):
  # xvfb-run -a build/bin/flexnav_bench_video [FRAMES ROUNDS].
  add_executable(flexnav_bench_video bench_video.cpp)
  target_link_libraries(flexnav_bench_video PRIVATE flexnav_render VTK::IOImage)
  target_compile_definitions(flexnav_bench_video PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  vtk_module_autoinit(TARGETS flexnav_bench_video MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
endif ()

# The live path's latency to an OpenIGTLink client in its own process (not run by ctest): build/bin/flexnav_bench_igtl
# (5 runs at 32 x 100 Hz and 64 x 200 Hz against their p99 targets) [--sensors N --rate HZ --runs R --target-ms T | --sweep].
add_executable(flexnav_bench_igtl bench_igtl.cpp igtl_latency_client.cpp)
target_link_libraries(flexnav_bench_igtl PRIVATE flexnav_io_sim flexnav_io flexnav_core FlexNav::OpenIGTLink pthread)
target_include_directories(flexnav_bench_igtl PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(flexnav_bench_igtl PRIVATE "FLEXNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

# The firmware's encoders and the example firmware's tick on a simulated board: build/bin/flexnav_bench_firmware.
add_executable(flexnav_bench_firmware bench_firmware.cpp)
target_link_libraries(flexnav_bench_firmware PRIVATE flexnav_firmware_simulated_board benchmark::benchmark)
