# The demo's steps: calibration, registration, the procedure through the device (io/sim), the
# shapes judged against the truth (core), the pictures and the report.
add_library(flexnav_demo STATIC
  demo_calibration_step.cpp
  demo_registration_step.cpp
  demo_report.cpp
  demo_run.cpp)
target_link_libraries(flexnav_demo PUBLIC flexnav_render flexnav_ui_common flexnav_io_sim flexnav_vision flexnav_io
  flexnav_sim flexnav_core nlohmann_json::nlohmann_json)
