# The firmware encoder on the host, linked alone: what a device maker flashes.
add_executable(flexnav_firmware_tests test_firmware.cpp)
target_link_libraries(flexnav_firmware_tests PRIVATE flexnav_firmware GTest::gtest_main)
gtest_discover_tests(flexnav_firmware_tests DISCOVERY_TIMEOUT 60)

# The example firmware on simulated ICM-20948s (also the benchmark's board), decoded by FlexNav's decoder.
add_library(flexnav_firmware_simulated_board OBJECT simulated_icm20948.cpp simulated_board.cpp)
target_include_directories(flexnav_firmware_simulated_board PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(flexnav_firmware_simulated_board PUBLIC flexnav_firmware_example)
add_executable(flexnav_firmware_example_tests test_firmware_example.cpp)
target_link_libraries(flexnav_firmware_example_tests PRIVATE flexnav_firmware_simulated_board flexnav_io GTest::gtest_main)
target_include_directories(flexnav_firmware_example_tests PRIVATE "${PROJECT_SOURCE_DIR}")
gtest_discover_tests(flexnav_firmware_example_tests DISCOVERY_TIMEOUT 60)

# The encoder and the example cross-compiled for a Cortex-M4, linked without a C library; skipped without arm-none-eabi-gcc.
add_test(NAME firmware_cortex_m4 COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cross_compile_cortex_m4.sh"
         "${PROJECT_SOURCE_DIR}/resources/firmware" "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/cortex_m4")
set_tests_properties(firmware_cortex_m4 PROPERTIES SKIP_RETURN_CODE 77)
