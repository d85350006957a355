#include "core/geometry/path_smoothing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace flexnav {

namespace {

// Pure pursuit aims at the midline this far ahead (in bend radii): shorter oscillates after
// a saturated turn, longer cuts corners (measured on the demo colon: 2/3 gives the least rms).
constexpr double kLookAheadOfRadius = 2.0 / 3.0;
// Curvature may go from zero to its limit over this much arc: a shaft bends gradually.
constexpr double kCurvatureRamp_mm = 10.0;

Polyline gaussianSmooth(const Polyline& points, double sigma_samples) {
  const int n = static_cast<int>(points.size());
  const int half = static_cast<int>(std::ceil(3.0 * sigma_samples));
  std::vector<double> kernel(2 * half + 1);
  for (int k = -half; k <= half; ++k)
    kernel[k + half] = std::exp(-0.5 * k * k / (sigma_samples * sigma_samples));
  // Point-reflection about the ends keeps the end points and end tangents in place.
  auto sample = [&](int i) -> Eigen::Vector3d {
    if (i < 0) return 2.0 * points.front() - points[std::min(-i, n - 1)];
    if (i >= n) return 2.0 * points.back() - points[std::max(2 * (n - 1) - i, 0)];
    return points[i];
  };
  Polyline out(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight = 0.0;
    for (int k = -half; k <= half; ++k) {
      sum += kernel[k + half] * sample(i + k);
      weight += kernel[k + half];
    }
    out[i] = sum / weight;
  }
  return out;
}

Eigen::Vector3d unitTangent(const Polyline& p, size_t i) { return (p[i + 1] - p[i]).normalized(); }

double turningAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

double minBendRadius(const Polyline& uniform_points, double spacing_mm, double window_mm) {
  if (uniform_points.size() < 3) return INFINITY;
  const int window = std::max(1, static_cast<int>(std::lround(window_mm / spacing_mm)));
  std::vector<double> turn(uniform_points.size() - 2);
  for (size_t i = 0; i + 2 < uniform_points.size(); ++i)
    turn[i] = turningAngle(unitTangent(uniform_points, i), unitTangent(uniform_points, i + 1));
  double max_curvature = 0.0;
  double running = 0.0;
  for (size_t i = 0; i < turn.size(); ++i) {
    running += turn[i];
    if (i >= static_cast<size_t>(window)) running -= turn[i - window];
    const int count = std::min<int>(i + 1, window);
    max_curvature = std::max(max_curvature, running / (count * spacing_mm));
  }
  return max_curvature > 0.0 ? 1.0 / max_curvature : INFINITY;
}

namespace {

// The midline point nearest to p, searched forward from the last one only, so that a tip
// swinging wide never jumps to the other leg of a hairpin.
size_t advanceNearest(const Polyline& m, const Eigen::Vector3d& p, size_t from, size_t window) {
  size_t best = from;
  for (size_t j = from; j < std::min(m.size(), from + window); ++j)
    if ((m[j] - p).squaredNorm() < (m[best] - p).squaredNorm()) best = j;
  return best;
}

Eigen::Quaterniond startFrame(const Eigen::Vector3d& tangent, const Eigen::Vector3d& up) {
  Eigen::Vector3d n2 = up - up.dot(tangent) * tangent;
  if (n2.norm() < 1e-6) n2 = tangent.unitOrthogonal();
  n2.normalize();
  Eigen::Matrix3d frame;
  frame << tangent, n2.cross(tangent), n2;
  return Eigen::Quaterniond(frame);
}

// Pure-pursuit curvature toward `aim` (Coulter 1992: kappa = 2 lateral / distance^2), as the
// Bishop rate (w1, w2) of a frame whose x axis is the tangent: dT/ds = w2 n1 - w1 n2.
Eigen::Vector2d pursuitRate(const Pose& frame, const Eigen::Vector3d& aim) {
  const Eigen::Vector3d local = frame.orientation.conjugate() * (aim - frame.position_mm);
  const double distance_sq = std::max(local.squaredNorm(), 1e-9);
  return {-2.0 * local.z() / distance_sq, 2.0 * local.y() / distance_sq};
}

Eigen::Vector2d clampNorm(const Eigen::Vector2d& v, double limit) {
  return v.norm() > limit ? Eigen::Vector2d(v * (limit / v.norm())) : v;
}

}  // namespace

Polyline FollowablePath::knotPositions() const {
  Polyline points;
  for (const Pose& p : curve.knotFrames()) points.push_back(p.position_mm);
  return points;
}

FollowablePath fitFollowablePath(const Polyline& midline, double min_bend_radius_mm,
                                 const Eigen::Vector3d& up, double spacing_mm) {
  // Midline every 1 mm, lightly smoothed (CT voxel steps are not anatomy).
  const Polyline m = resampleUniform(gaussianSmooth(resampleUniform(midline, 1.0), 3.0), 1.0);
  if (cumulativeArcLength(m).back() < 10.0 * spacing_mm)
    throw std::invalid_argument("path is too short to follow (under 10 steps)");
  const size_t look_ahead = static_cast<size_t>(std::lround(kLookAheadOfRadius * min_bend_radius_mm));
  const double max_rate = 1.0 / min_bend_radius_mm;
  const double max_rate_change = max_rate * spacing_mm / kCurvatureRamp_mm;

  const Eigen::Vector3d first_tangent = (m[std::min(look_ahead, m.size() - 1)] - m.front()).normalized();
  const Pose start{m.front(), startFrame(first_tangent, up)};
  std::vector<Eigen::Vector2d> knots = {Eigen::Vector2d::Zero()};
  Pose frame = start;
  size_t nearest = 0;
  for (size_t k = 0; k < 4 * m.size() / spacing_mm; ++k) {
    nearest = advanceNearest(m, frame.position_mm, nearest, 2 * look_ahead + 4);
    const size_t aim = std::min(m.size() - 1, nearest + look_ahead);
    const Eigen::Vector3d to_aim = m[aim] - frame.position_mm;
    if (aim == m.size() - 1 && to_aim.dot(frame.orientation * Eigen::Vector3d::UnitX()) <= 0.0) break;
    const Eigen::Vector2d wanted = clampNorm(pursuitRate(frame, m[aim]), max_rate);
    const Eigen::Vector2d next = knots.back() + clampNorm(wanted - knots.back(), max_rate_change);
    frame = CurvatureCurve::step(frame, knots.back(), next, spacing_mm, spacing_mm);
    knots.push_back(next);
  }
  if (knots.size() < 2) throw std::invalid_argument("path could not be followed");
  double max_curvature = 0.0;
  for (const auto& w : knots) max_curvature = std::max(max_curvature, w.norm());
  FollowablePath result{CurvatureCurve(start, spacing_mm, std::move(knots))};
  result.min_bend_radius_mm = max_curvature > 0.0 ? 1.0 / max_curvature : INFINITY;
  double sum_squares = 0.0;
  const Polyline points = result.knotPositions();
  for (const auto& p : points) {
    const double d = distanceToPolyline(p, m);
    result.max_deviation_mm = std::max(result.max_deviation_mm, d);
    sum_squares += d * d;
  }
  result.rms_deviation_mm = std::sqrt(sum_squares / points.size());
  return result;
}

}  // namespace flexnav
