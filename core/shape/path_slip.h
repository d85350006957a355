#pragma once
// How far each sensor has slipped back along the lumen since the shaft first went through there.
// The path memory places a sensor at path arc = shaft arc + insertion depth; while a loop forms
// the path lengthens, and beyond the loop the shaft advances less than the handle pushes (the tip
// may even retract). A sensor's tangent says where it is: it matches what the lumen atlas
// (core/shape/lumen_atlas.h) holds at its true place. Each update registers every sensor's tangent
// against the atlas around where it was last placed (a parabola through the mismatch at a few
// shifts: its curvature is how much the lumen there tells), takes a step toward the best shift,
// and smooths the slips along the shaft, where they vary slowly (one loop adds one length to
// everything beyond it). Registering against the path memory instead fails: the sensors keep
// rewriting it at their wrongly placed places, so it follows their error.
#include <vector>

#include "core/shape/lumen_atlas.h"

namespace flexnav {

struct PathSlipSettings {
  double probe_mm = 2.0;          // shifts tried: -2, -1, 0, +1, +2 probes around the last slip
  double gain = 0.1;              // step toward the best shift per update, at full confidence
  double confident_curvature = 1e-4;  // mismatch curvature (per mm^2) of a well-bent lumen (1/70 mm)
  double neighbour_weight = 0.3;  // smoothing along the shaft, per update
  double max_slip_mm = 150.0;
};

class PathSlip {
 public:
  explicit PathSlip(const PathSlipSettings& settings = {}) : settings_(settings) {}

  /// Updates and returns each sensor's slip (mm; instrument order) from its tangent now.
  const std::vector<double>& update(const LumenAtlas& atlas, double depth_mm,
                                    const std::vector<double>& arcs_mm, const std::vector<Eigen::Vector3d>& tangents);

 private:
  PathSlipSettings settings_;
  std::vector<double> slips_;
};

}  // namespace flexnav
