# The microcontroller side of the wire protocol, a product of its own (what a device maker
# flashes): portable C99, built here for the host; io/ links it to decode what it encodes.
add_library(flexnav_firmware STATIC flexnav_frame.c flexnav_text_line.c)
set_target_properties(flexnav_firmware PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(flexnav_firmware PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
add_subdirectory(example)
