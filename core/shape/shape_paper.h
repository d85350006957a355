#pragma once
// The paper's shape (sections 3-4): every sensor's position from its own double-integrated
// trajectory (eqs. 2-9) and the base's, joined by an interpolating cubic B-spline in arc
// (Eigen's spline fitting). Past the last sensor the shaft goes straight on.
#include <vector>

#include "core/shape/shape_curve.h"

namespace flexnav {

/// `positions_mm[i]` at `arcs_mm[i]` (sorted, > 0); the spline starts at `base_mm` (arc 0).
/// Throws std::invalid_argument for fewer than one sensor or unsorted arcs.
std::vector<CentrelineSample> splineCentreline(const Eigen::Vector3d& base_mm, const Eigen::Vector3d& base_normal,
                                               const std::vector<double>& arcs_mm,
                                               const std::vector<Eigen::Vector3d>& positions_mm,
                                               double length_mm, double step_mm);

}  // namespace flexnav
