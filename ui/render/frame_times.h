#pragma once
// Where a rendered frame's time goes (wall clock, ms): the scene renderer's own breakdown, for
// the render benchmark and for anyone asking why a frame is slow.
#include <chrono>

class vtkRenderer;

namespace flexnav {

struct FrameTimes {
  double geometry_ms = 0.0;     // the instrument, sensors, plan colours, truth line, caption and camera set
  double legends_ms = 0.0;      // the legends' pictures drawn anew: only in a frame where a legend changes
  double scene_ms = 0.0;        // the 3D layer drawn: meshes, tube, beads, plan
  double annotations_ms = 0.0;  // the 2D layer drawn: the legends' pictures and the caption
  double render_ms = 0.0;       // the window's whole Render(): both layers and the frame's finish (on a
                                // software renderer, waiting for its rasterising threads)
  double capture_ms = 0.0;      // the picture read back and copied for the writer (render() only)
};

class Stopwatch {
 public:
  double ms() const { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Times each Render() of one renderer (its StartEvent to its EndEvent). Outlived by the renderer.
class RendererTimer {
 public:
  explicit RendererTimer(vtkRenderer* renderer);
  ~RendererTimer();
  RendererTimer(const RendererTimer&) = delete;
  RendererTimer& operator=(const RendererTimer&) = delete;
  double lastMs() const { return last_ms_; }

 private:
  void started() { since_start_ = Stopwatch(); }
  void ended() { last_ms_ = since_start_.ms(); }

  vtkRenderer* renderer_;
  unsigned long started_tag_ = 0, ended_tag_ = 0;
  Stopwatch since_start_;
  double last_ms_ = 0.0;
};

}  // namespace flexnav
