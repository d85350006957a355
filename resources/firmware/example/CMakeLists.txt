# The example firmware (README.md), built here for the host without a board: the host test and
# benchmark link it with a simulated one (tests/firmware/simulated_board.h), a device with its own.
add_library(flexnav_firmware_example STATIC flexnav_example.c icm20948.c)
set_target_properties(flexnav_firmware_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(flexnav_firmware_example PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flexnav_firmware_example PUBLIC flexnav_firmware)
