#include "core/sim/deforming_insertion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/units.h"
#include "core/sim/follow_the_leader.h"

namespace flexnav {

DeformingInsertionMotion::DeformingInsertionMotion(const CurvatureCurve& path, double instrument_length_mm,
                                                   MotionProfile tip_depth_mm, const PathDeformation& deformation)
    : curvature_(path.curvatureKnots()), start_(path.knotFrames().front()), knot_spacing_mm_(path.knotSpacing_mm()),
      length_mm_(instrument_length_mm), tip_depth_(std::move(tip_depth_mm)), deformation_(deformation),
      before_(path), after_(pathAt(1.0)) {
  if (!(deformation.to_mm > deformation.from_mm) || !(deformation.end_s > deformation.start_s))
    throw std::invalid_argument("a path deformation needs a stretch of path and a time span");
}

double DeformingInsertionMotion::deformation(double t_s) const {
  return minimumJerk((t_s - deformation_.start_s) / (deformation_.end_s - deformation_.start_s));
}

double DeformingInsertionMotion::lastDeformation(double t_s) const { return deformation(t_s - 0.01); }

CurvatureCurve DeformingInsertionMotion::pathAt(double fraction) const {
  std::vector<Eigen::Vector2d> knots = curvature_;
  const double width = deformation_.to_mm - deformation_.from_mm;
  for (size_t k = 0; k < knots.size(); ++k) {
    const double u = (k * knot_spacing_mm_ - deformation_.from_mm) / width;
    if (u <= 0.0 || u >= 1.0) continue;
    const double window = 0.5 * (1.0 - std::cos(2.0 * kPi * u));
    knots[k] *= 1.0 + fraction * deformation_.gain * window;
  }
  return CurvatureCurve(start_, knot_spacing_mm_, std::move(knots));
}

std::vector<Pose> DeformingInsertionMotion::segmentFrames(double t_s, const std::vector<double>& arcs_mm) const {
  const double fraction = deformation(t_s);
  const double tip = tip_depth_.valueAt(t_s);
  if (fraction <= 0.0) return followTheLeaderFrames(before_, length_mm_, tip, arcs_mm);
  if (fraction >= 1.0) return followTheLeaderFrames(after_, length_mm_, tip, arcs_mm);
  return followTheLeaderFrames(pathAt(fraction), length_mm_, tip, arcs_mm);
}

}  // namespace flexnav
