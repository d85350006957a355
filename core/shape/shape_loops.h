#pragma once
// The loops of a series of shapes, as `flexnav shape` reports them and `render` captions them:
// per shape the shaft's loops in view (core/shape/loop_detection.h) and the loop forming or held,
// from one detector fed the shapes in turn (core/shape/forming_loop.h); and per loop formed, what
// its one summary line tells.
#include <optional>
#include <vector>

#include "core/shape/forming_loop.h"
#include "core/shape/loop_detection.h"
#include "core/shape/shape_tracker.h"

namespace flexnav {

struct ShapeLoops {
  std::vector<LoopEvent> coils;        // the shaft looping in a view along an axis
  std::optional<FormingLoop> forming;  // the tip lagging the handle
};

/// One per shape; `sensor_arcs_mm` the instrument's.
std::vector<ShapeLoops> loopsOfShapes(const std::vector<TimedShape>& shapes, const std::vector<double>& sensor_arcs_mm);
/// The forming loop alone, one per shape.
std::vector<std::optional<FormingLoop>> formingLoopsOf(const std::vector<TimedShape>& shapes,
                                                       const std::vector<double>& sensor_arcs_mm);

struct FormingLoopSummary {
  double began_s = 0.0;  // when the tip last kept up with the handle
  double seen_s = 0.0;   // the first shape that told it
  double tip_lag_mm = 0.0;                    // the largest lag while it was told
  double arc_from_mm = 0.0, arc_to_mm = 0.0;  // where along the shaft, at that lag
};

/// One per loop formed (each time the loop's beginning changes), in order; `loops` per shape.
std::vector<FormingLoopSummary> formingLoopSummaries(const std::vector<TimedShape>& shapes, const std::vector<ShapeLoops>& loops);

}  // namespace flexnav
