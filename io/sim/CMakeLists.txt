# The simulated rig: the virtual microcontroller and tracker, the simulation's files and the
# rendered stereo pair. The only io that links the simulator; product libraries never link it.
add_library(flexnav_io_sim STATIC
  loop_truth_json.cpp
  simulated_stream.cpp
  simulation_files.cpp
  synthetic_stereo.cpp
  virtual_device.cpp)
target_link_libraries(flexnav_io_sim PUBLIC flexnav_vision flexnav_io flexnav_sim)
