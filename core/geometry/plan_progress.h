#pragma once
// The instrument against the pre-operative plan (a planned path, e.g. the colon's midline from
// the caecum's opposite end, the rectum, to the caecum): how far each point of the instrument is
// from the plan and where along the plan it is, and for the tip what a clinician reads: its
// distance to the plan, how far along the plan it has come, and what remains to the plan's end.
#include <vector>

#include "core/geometry/polyline.h"

namespace flexnav {

struct PlanProgress {
  std::vector<double> distance_mm;  // per instrument point, to the nearest point of the plan
  std::vector<double> plan_arc_mm;  // per instrument point, the plan's arc at that nearest point
  double tip_distance_mm = 0.0;     // the last instrument point's
  double tip_plan_arc_mm = 0.0;
  double plan_length_mm = 0.0;
  double remaining_mm = 0.0;        // along the plan from the tip's nearest point to its end
};

/// Throws std::invalid_argument for a plan of fewer than 2 points or an empty instrument.
PlanProgress planProgress(const Polyline& plan, const Polyline& instrument);

}  // namespace flexnav
