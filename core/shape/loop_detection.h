#pragma once
// Loops of the shaft (the clinical reason for shape display: an alpha or N loop in the sigmoid
// stretches the colon). In a view along one axis a loop shows as the shaft crossing itself, and
// as the projected tangent winding a full turn; either one is reported, with its arc range.
#include <string>
#include <vector>

#include "core/shape/shape_curve.h"

namespace flexnav {

struct LoopEvent {
  double arc_from_mm = 0.0, arc_to_mm = 0.0;  // the stretch of shaft that forms the loop
  double turning_deg = 0.0;                    // signed projected turning over that stretch
  bool crossing = false;                       // the shaft crosses itself in this view
  std::string view;                            // "x", "y" or "z": the axis looked along
};

struct LoopDetectionSettings {
  double window_mm = 400.0;  // longest stretch that counts as one loop: a 12 cm wide alpha loop
  double min_turning_deg = 360.0;
  double min_separation_mm = 50.0;  // crossings of nearer stretches are bends, not loops
};

/// Loops in views along the world axes, overlapping ones merged (the larger kept).
std::vector<LoopEvent> detectLoops(const std::vector<CentrelineSample>& centreline,
                                   const LoopDetectionSettings& settings = {});

}  // namespace flexnav
