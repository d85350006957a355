#include "core/geometry/curvature_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexnav {

namespace {

// Fixed substep count: the result is a smooth function of the end point, and knot frames are
// produced by the same routine, so frameAt is continuous across knots.
constexpr int kSubsteps = 4;

Eigen::Quaterniond expRotation(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1, 0.5 * rotation_vector.x(),
                                               0.5 * rotation_vector.y(),
                                               0.5 * rotation_vector.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

}  // namespace

CurvatureCurve::CurvatureCurve(const Pose& start, double knot_spacing_mm,
                               std::vector<Eigen::Vector2d> curvature_per_mm)
    : knot_spacing_mm_(knot_spacing_mm), curvature_(std::move(curvature_per_mm)) {
  if (curvature_.size() < 2 || !(knot_spacing_mm_ > 0.0))
    throw std::invalid_argument("curvature curve needs >= 2 knots and a positive spacing");
  knot_frames_.reserve(curvature_.size());
  knot_frames_.push_back(start);
  for (size_t k = 1; k < curvature_.size(); ++k)
    knot_frames_.push_back(step(knot_frames_.back(), curvature_[k - 1], curvature_[k],
                                knot_spacing_mm_, knot_spacing_mm_));
}

Eigen::Vector3d CurvatureCurve::rateAt(double arc_mm) const {
  if (arc_mm <= 0.0 || arc_mm >= length_mm()) return Eigen::Vector3d::Zero();
  const double u = arc_mm / knot_spacing_mm_;
  const size_t k = std::min(static_cast<size_t>(u), curvature_.size() - 2);
  const double f = u - k;
  const Eigen::Vector2d w = (1.0 - f) * curvature_[k] + f * curvature_[k + 1];
  return {0.0, w.x(), w.y()};
}

double CurvatureCurve::curvatureAt(double arc_mm) const { return rateAt(arc_mm).norm(); }

Pose CurvatureCurve::step(const Pose& from, const Eigen::Vector2d& w0, const Eigen::Vector2d& w1,
                          double spacing_mm, double length_mm) {
  auto rate = [&](double s) {
    const Eigen::Vector2d w = w0 + (s / spacing_mm) * (w1 - w0);
    return Eigen::Vector3d(0.0, w.x(), w.y());
  };
  Pose p = from;
  const double h = length_mm / kSubsteps;
  for (int i = 0; i < kSubsteps; ++i) {
    const double s = i * h;
    // Midpoint rule for the rotation; position integrates the tangent at mid-step.
    const Eigen::Quaterniond half = p.orientation * expRotation(0.5 * h * rate(s + 0.25 * h));
    p.position_mm += h * (half * Eigen::Vector3d::UnitX());
    p.orientation = (p.orientation * expRotation(h * rate(s + 0.5 * h))).normalized();
  }
  return p;
}

Pose CurvatureCurve::frameAt(double arc_mm) const {
  if (arc_mm <= 0.0) {
    const Pose& p = knot_frames_.front();
    return {p.position_mm + arc_mm * (p.orientation * Eigen::Vector3d::UnitX()), p.orientation};
  }
  if (arc_mm >= length_mm()) {
    const Pose& p = knot_frames_.back();
    return {p.position_mm + (arc_mm - length_mm()) * (p.orientation * Eigen::Vector3d::UnitX()),
            p.orientation};
  }
  const size_t k = std::min(static_cast<size_t>(arc_mm / knot_spacing_mm_), knot_frames_.size() - 2);
  return step(knot_frames_[k], curvature_[k], curvature_[k + 1], knot_spacing_mm_,
              arc_mm - k * knot_spacing_mm_);
}

}  // namespace flexnav
