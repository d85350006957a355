# The off-screen scene (organ meshes, the tube, the plan, captions), its frame and video writer,
# the window capture, the paper's plots and the ParaView state: the program's, the render
# benchmark's and tests'.
find_package(X11 REQUIRED)
# FFmpeg's libraries, which VTK's FFMPEG writer links too: the H.264 (libx264) MP4 writer, and
# avutil to quiet FFmpeg's per-frame log lines.
find_library(FLEXNAV_AVCODEC avcodec REQUIRED)
find_library(FLEXNAV_AVFORMAT avformat REQUIRED)
find_library(FLEXNAV_AVUTIL avutil REQUIRED)
find_library(FLEXNAV_SWSCALE swscale REQUIRED)
add_library(flexnav_render STATIC
  calibration_plot.cpp
  display_check.cpp
  frame_times.cpp
  instrument_tube.cpp
  legend_pictures.cpp
  mp4_writer.cpp
  picture_writer.cpp
  paraview_state.cpp
  polydata_in_place.cpp
  scene_instant.cpp
  scene_renderer.cpp
  signals_plot.cpp
  video_writer.cpp
  window_capture.cpp)
target_include_directories(flexnav_render PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(flexnav_render PUBLIC flexnav_ui_common flexnav_io flexnav_core FlexNav::VTK X11::X11
  ${FLEXNAV_AVFORMAT} ${FLEXNAV_AVCODEC} ${FLEXNAV_SWSCALE} ${FLEXNAV_AVUTIL}
  VTK::FiltersGeneral VTK::FiltersSources VTK::IOGeometry VTK::IOImage VTK::IOMovie VTK::IOFFMPEG VTK::IOOggTheora
  VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::ChartsCore
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::ViewsContext2D)
# VTK's object factories (the OpenGL window, FreeType text, the charts' context) register in the
# translation units compiled with these definitions: the ones that make the windows.
vtk_module_autoinit(TARGETS flexnav_render MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingContextOpenGL2)
