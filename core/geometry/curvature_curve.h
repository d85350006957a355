#pragma once
// A space curve defined by its Bishop (rotation-minimising) curvature along arc length.
//
// The frame R(s) = [tangent n1 n2] obeys dR/ds = R [w(s)]x with w = (0, w1, w2) in 1/mm
// (no twist, so the frame is parallel-transported), and dp/ds = R e_x. w is piecewise linear
// between knots, so position is C2 and frames C1 in arc: smooth enough for honest
// accelerometer and gyroscope signals. Outside [0, length] the curve continues straight.
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

class CurvatureCurve {
 public:
  /// `curvature_per_mm[k]` = (w1, w2) at arc k * knot_spacing_mm. Needs >= 2 knots.
  CurvatureCurve(const Pose& start, double knot_spacing_mm,
                 std::vector<Eigen::Vector2d> curvature_per_mm);

  /// Frame at any arc: position and the rotation from the local frame (x = tangent) to world.
  Pose frameAt(double arc_mm) const;
  double length_mm() const { return knot_spacing_mm_ * (curvature_.size() - 1); }
  /// Curvature magnitude (1/mm) at an arc.
  double curvatureAt(double arc_mm) const;
  double knotSpacing_mm() const { return knot_spacing_mm_; }
  const std::vector<Eigen::Vector2d>& curvatureKnots() const { return curvature_; }
  /// Knot frames, one per knot (the curve passes through their positions).
  const std::vector<Pose>& knotFrames() const { return knot_frames_; }

  /// The frame `length_mm` on from `from` with the rate going linearly from w0 to w1 over one
  /// knot spacing `spacing_mm`: the step the curve itself takes, for builders that steer.
  static Pose step(const Pose& from, const Eigen::Vector2d& w0, const Eigen::Vector2d& w1,
                   double spacing_mm, double length_mm);

 private:
  Eigen::Vector3d rateAt(double arc_mm) const;  // (0, w1, w2), zero outside the curve

  double knot_spacing_mm_;
  std::vector<Eigen::Vector2d> curvature_;
  std::vector<Pose> knot_frames_;
};

}  // namespace flexnav
