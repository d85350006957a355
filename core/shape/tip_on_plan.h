#pragma once
// The tip against the pre-operative plan over a run (core/geometry/plan_progress.h): how far the
// tracked tip stays from the plan, next to how far the true tip does, and where it ends.
#include <vector>

#include "core/geometry/centreline.h"
#include "core/geometry/polyline.h"
#include "core/shape/shape_tracker.h"

namespace flexnav {

struct TipOnPlan {
  int times = 0;                                  // shapes with a truth at their time
  double tip_rms_mm = 0.0, tip_max_mm = 0.0;      // the tracked tip's distance to the plan, over those
  double true_tip_rms_mm = 0.0;                   // the true tip's
  double last_tip_mm = 0.0, last_along_mm = 0.0;  // the last shape's: off the plan, how far along it
};

/// `shapes` and `truth` in the plan's frame; all zero when no shape has a truth at its time.
/// Throws std::invalid_argument for a plan of fewer than 2 points.
TipOnPlan tipOnPlan(const std::vector<TimedShape>& shapes, const std::vector<TruthCentreline>& truth, const Polyline& plan);

}  // namespace flexnav
