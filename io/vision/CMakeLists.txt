# Stereo vision (OpenCV; never opencv_viz, which pulls the system VTK in): its own library so
# that the VTK module does not link OpenCV.
add_library(flexnav_vision STATIC
  image_file.cpp
  stereo_calibration.cpp
  stereo_reprojection.cpp
  stereo_rig.cpp
  stereo_triangulation.cpp)
target_include_directories(flexnav_vision PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(flexnav_vision PUBLIC flexnav_io ${OpenCV_LIBS} Ceres::ceres PRIVATE ZLIB::ZLIB)
