# The simulated rig: the virtual microcontroller and tracker (alone or as a whole procedure
# through the live path), the stylus, the stereo camera over the cradle, the simulation's files.
# The only io that links the simulator; product libraries never link it.
add_library(flexnav_io_sim STATIC
  loop_truth_json.cpp
  procedure_through_device.cpp
  simulated_cradle_camera.cpp
  simulated_stream.cpp
  simulated_stylus.cpp
  simulation_files.cpp
  synthetic_stereo.cpp
  virtual_device.cpp
  virtual_device_thread.cpp)
target_link_libraries(flexnav_io_sim PUBLIC flexnav_vision flexnav_io flexnav_sim)
