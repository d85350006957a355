#include "core/shape/shape_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/common/units.h"

namespace flexnav {

namespace {

Eigen::Vector3d truthPointAt(const TruthCentreline& truth, double arc_mm) {
  const auto found = std::lower_bound(truth.points.begin(), truth.points.end(), arc_mm - 1e-6,
                                      [](const CentrelinePoint& p, double a) { return p.arc_mm < a; });
  if (found == truth.points.end() || std::abs(found->arc_mm - arc_mm) > 1e-6)
    throw std::invalid_argument("the truth has no point at arc " + std::to_string(arc_mm) +
                                " mm: its arc step must divide the shape's");
  return found->position_mm;
}

// The true centreline's direction at `arc_mm`, from its neighbouring points.
Eigen::Vector3d truthTangentAt(const TruthCentreline& truth, double arc_mm) {
  const auto& points = truth.points;
  const auto found = std::lower_bound(points.begin(), points.end(), arc_mm - 1e-6,
                                      [](const CentrelinePoint& p, double a) { return p.arc_mm < a; });
  const auto k = static_cast<size_t>(found - points.begin());
  const size_t before = k > 0 ? k - 1 : 0, after = std::min(k + 1, points.size() - 1);
  return (points[after].position_mm - points[before].position_mm).normalized();
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

}  // namespace

const TruthCentreline* truthAt(const std::vector<TruthCentreline>& truth, double t_s) {
  const auto found = std::lower_bound(truth.begin(), truth.end(), t_s - 1e-6,
                                      [](const TruthCentreline& c, double t) { return c.t_s < t; });
  return found != truth.end() && std::abs(found->t_s - t_s) < 1e-6 ? &*found : nullptr;
}

ShapeError compareWithTruth(const std::vector<TimedShape>& shapes, const std::vector<TruthCentreline>& truth) {
  ShapeError e;
  double sum = 0.0, tip_sum = 0.0, tangent_sum = 0.0;
  for (const TimedShape& shape : shapes) {
    const TruthCentreline* t = truthAt(truth, shape.t_s);
    if (!t || shape.shape.centreline.empty()) continue;
    for (const CentrelineSample& p : shape.shape.centreline) {
      const double d = (p.position_mm - truthPointAt(*t, p.arc_mm)).norm();
      sum += d * d;
      e.max_mm = std::max(e.max_mm, d);
      const double turned = angle_deg(p.frame.col(0), truthTangentAt(*t, p.arc_mm));
      tangent_sum += turned * turned;
      e.tangent_max_deg = std::max(e.tangent_max_deg, turned);
      ++e.points;
    }
    const double tip = (shape.shape.centreline.back().position_mm - t->points.back().position_mm).norm();
    tip_sum += tip * tip;
    e.tip_max_mm = std::max(e.tip_max_mm, tip);
    ++e.frames;
  }
  if (e.points > 0) e.rms_mm = std::sqrt(sum / e.points);
  if (e.points > 0) e.tangent_rms_deg = std::sqrt(tangent_sum / e.points);
  if (e.frames > 0) e.tip_rms_mm = std::sqrt(tip_sum / e.frames);
  return e;
}

}  // namespace flexnav
