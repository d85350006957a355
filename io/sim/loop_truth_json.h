#pragma once
// The simulated loop's ground truth, truth_loop.json beside the other truth files:
//   {"from_mm", "to_mm", "bulge_mm", "start_s", "peak_s", "relaxed_s",
//    "samples": [{"t", "bulge_mm", "extra_length_mm", "tip_lag_mm", "tip_path_arc_mm", "shaft_depth_mm"}, ...]}
// so that a loop event's start and tip lag can be checked against it.
#include <string>

#include "core/sim/loop_forming_insertion.h"

namespace flexnav {

/// Writes it atomically, one sample every `every_s`; returns the path written.
std::string writeLoopTruth(const std::string& folder, const LoopFormingInsertionMotion& loop, double every_s = 0.1);

}  // namespace flexnav
