#include "core/path_smoothing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace flexnav {

namespace {

// Pure pursuit aims at the midline this far ahead (in bend radii): shorter oscillates after
// a saturated turn, longer cuts corners (measured on the demo colon: 2/3 gives the least rms).
constexpr double kLookAheadOfRadius = 2.0 / 3.0;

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

// A weighted mean of rates within a bound stays within it: smoothing keeps the bend radius.
std::vector<Eigen::Vector2d> gaussianSmoothKnots(const std::vector<Eigen::Vector2d>& knots,
                                                 double sigma_knots) {
  const int n = static_cast<int>(knots.size());
  const int half = static_cast<int>(std::ceil(3.0 * sigma_knots));
  std::vector<Eigen::Vector2d> out(n, Eigen::Vector2d::Zero());
  for (int i = 0; i < n; ++i) {
    double weight = 0.0;
    for (int k = std::max(0, i - half); k <= std::min(n - 1, i + half); ++k) {
      const double w = std::exp(-0.5 * (k - i) * (k - i) / (sigma_knots * sigma_knots));
      out[i] += w * knots[k];
      weight += w;
    }
    out[i] /= weight;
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

double distanceToPolyline(const Eigen::Vector3d& p, const Polyline& line) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d d = line[i + 1] - line[i];
    const double f = std::clamp((p - line[i]).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (line[i] + f * d - p).norm());
  }
  return best;
}

// The midline point nearest to p, searched forward from the last one only, so that a tip
// swinging wide never jumps to the other leg of a hairpin.
size_t advanceNearest(const Polyline& m, const Eigen::Vector3d& p, size_t from, size_t window) {
  size_t best = from;
  for (size_t j = from; j < std::min(m.size(), from + window); ++j)
    if ((m[j] - p).squaredNorm() < (m[best] - p).squaredNorm()) best = j;
  return best;
}

}  // namespace

FollowablePath fitFollowablePath(const Polyline& midline, double min_bend_radius_mm,
                                 double spacing_mm) {
  // Midline every 1 mm, lightly smoothed (CT voxel steps are not anatomy).
  const Polyline m = resampleUniform(gaussianSmooth(resampleUniform(midline, 1.0), 3.0), 1.0);
  if (cumulativeArcLength(m).back() < 10.0 * spacing_mm)
    throw std::invalid_argument("path is too short to follow (under 10 steps)");
  const size_t look_ahead = static_cast<size_t>(std::lround(kLookAheadOfRadius * min_bend_radius_mm));
  const double max_turn = spacing_mm / min_bend_radius_mm;  // per step: curvature <= 1/R exactly
  FollowablePath result;
  result.spacing_mm = spacing_mm;
  Eigen::Vector3d tip = m.front();
  Eigen::Vector3d tangent = (m[std::min(look_ahead, m.size() - 1)] - tip).normalized();
  result.points.push_back(tip);
  size_t nearest = 0;
  for (size_t step = 0; step < 4 * m.size() / spacing_mm; ++step) {
    nearest = advanceNearest(m, tip, nearest, 2 * look_ahead + 4);
    const size_t aim = std::min(m.size() - 1, nearest + look_ahead);
    const Eigen::Vector3d to_aim = m[aim] - tip;
    if (aim == m.size() - 1 && to_aim.dot(tangent) <= 0.0) break;  // passed the end
    const Eigen::Vector3d axis = tangent.cross(to_aim.normalized());
    const double angle = std::atan2(axis.norm(), tangent.dot(to_aim.normalized()));
    if (axis.norm() > 1e-12)
      tangent = (Eigen::AngleAxisd(std::min(angle, max_turn), axis.normalized()) * tangent).normalized();
    tip += spacing_mm * tangent;
    result.points.push_back(tip);
  }
  result.min_bend_radius_mm = minBendRadius(result.points, spacing_mm, spacing_mm);
  double sum_squares = 0.0;
  for (const auto& p : result.points) {
    const double d = distanceToPolyline(p, m);
    result.max_deviation_mm = std::max(result.max_deviation_mm, d);
    sum_squares += d * d;
  }
  result.rms_deviation_mm = std::sqrt(sum_squares / result.points.size());
  return result;
}

CurvatureCurve curvatureCurveThrough(const Polyline& p, double spacing_mm,
                                     const Eigen::Vector3d& up, double smoothing_mm) {
  if (p.size() < 3) throw std::invalid_argument("path needs at least 3 points");
  Eigen::Vector3d tangent = unitTangent(p, 0);
  Eigen::Vector3d n2 = up - up.dot(tangent) * tangent;
  if (n2.norm() < 1e-6) n2 = tangent.unitOrthogonal();
  n2.normalize();
  Eigen::Matrix3d frame;
  frame << tangent, n2.cross(tangent), n2;
  Eigen::Quaterniond orientation(frame);

  // Knot k sits at vertex k; the piecewise-linear rate around it integrates to the turn there.
  std::vector<Eigen::Vector2d> knots(p.size(), Eigen::Vector2d::Zero());
  for (size_t k = 1; k + 1 < p.size(); ++k) {
    const Eigen::Vector3d next = unitTangent(p, k);
    const Eigen::Vector3d axis = tangent.cross(next);
    const double angle = turningAngle(tangent, next);
    if (axis.norm() > 1e-12) {
      const Eigen::Vector3d rate_world = angle / spacing_mm * axis.normalized();
      const Eigen::Vector3d rate_local = orientation.conjugate() * rate_world;
      knots[k] = {rate_local.y(), rate_local.z()};
      orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())) * orientation;
    }
    tangent = next;
  }
  if (smoothing_mm > 0.0) knots = gaussianSmoothKnots(knots, smoothing_mm / spacing_mm);
  Pose start{p.front(), Eigen::Quaterniond(frame)};
  return CurvatureCurve(start, spacing_mm, std::move(knots));
}

}  // namespace flexnav
