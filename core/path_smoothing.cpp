#include "core/path_smoothing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ceres/ceres.h>

namespace flexnav {

namespace {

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

// Residuals of the path fit; each is a plain function of a few neighbouring points.
// Distance to the midline across it (not along it): the fitted path may be longer or shorter
// than the midline where it widens a hairpin, and a pull along the path would buckle it.
struct StayNearMidline {
  Eigen::Vector3d target;
  Eigen::Matrix3d across;  // projector onto the plane normal to the midline's tangent
  double weight;
  template <typename T> bool operator()(const T* p, T* r) const {
    const T d[3] = {p[0] - T(target[0]), p[1] - T(target[1]), p[2] - T(target[2])};
    for (int i = 0; i < 3; ++i)
      r[i] = T(weight) * (T(across(i, 0)) * d[0] + T(across(i, 1)) * d[1] + T(across(i, 2)) * d[2]);
    return true;
  }
};

struct MidlineMatch {
  Eigen::Vector3d point;
  Eigen::Matrix3d across;
};

// Nearest midline points, walking forward along the midline so that a point never matches the
// other leg of a hairpin.
std::vector<MidlineMatch> matchToMidline(const Polyline& points, const Polyline& midline,
                                         size_t max_step) {
  std::vector<MidlineMatch> matches;
  size_t segment = 0;
  for (const Eigen::Vector3d& p : points) {
    double best = INFINITY;
    size_t best_segment = segment;
    Eigen::Vector3d best_point = midline[segment];
    const size_t first = segment > 4 ? segment - 4 : 0;
    const size_t last = std::min(midline.size() - 1, segment + max_step);
    for (size_t j = first; j < last; ++j) {
      const Eigen::Vector3d d = midline[j + 1] - midline[j];
      const double f = std::clamp((p - midline[j]).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
      const Eigen::Vector3d q = midline[j] + f * d;
      if ((q - p).norm() < best) {
        best = (q - p).norm();
        best_segment = j;
        best_point = q;
      }
    }
    segment = best_segment;
    const Eigen::Vector3d t = (midline[segment + 1] - midline[segment]).normalized();
    matches.push_back({best_point, Eigen::Matrix3d::Identity() - t * t.transpose()});
  }
  return matches;
}

struct KeepSpacing {
  double spacing, weight;
  template <typename T> bool operator()(const T* a, const T* b, T* r) const {
    const T d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    r[0] = T(weight) * (ceres::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - T(spacing));
    return true;
  }
};

// Hinge on the cosine of the turning angle (smooth where the angle is zero, unlike the angle).
struct LimitBend {
  double min_cosine, weight;
  template <typename T> bool operator()(const T* a, const T* b, const T* c, T* r) const {
    const T u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const T v[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
    const T dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    const T norms = ceres::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) *
                                (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    const T cosine = dot / norms;
    r[0] = cosine < T(min_cosine) ? T(weight) * (T(min_cosine) - cosine) : T(0.0);
    return true;
  }
};

double distanceToPolyline(const Eigen::Vector3d& p, const Polyline& line) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d d = line[i + 1] - line[i];
    const double f = std::clamp((p - line[i]).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (line[i] + f * d - p).norm());
  }
  return best;
}

double minTurnRadius(const Polyline& p, double spacing_mm) { return minBendRadius(p, spacing_mm, spacing_mm); }

void solveWithBendWeight(Polyline& points, const Polyline& midline, double spacing_mm,
                         double min_cosine, double bend_weight) {
  // The midline is sampled every 1 mm: a point may be up to ~2 spacings beyond the last match.
  const std::vector<MidlineMatch> matches =
      matchToMidline(points, midline, static_cast<size_t>(std::ceil(2.0 * spacing_mm)) + 4);
  constexpr double kMidlineWeight = 0.1;   // 1/mm: a soft pull, the colon wall gives way
  constexpr double kEntryWeight = 10.0;    // the entry point (anus) stays put
  constexpr double kSpacingWeight = 10.0;  // 1/mm: the shaft does not stretch
  ceres::Problem problem;
  for (size_t i = 0; i < points.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<StayNearMidline, 3, 3>(
            new StayNearMidline{matches[i].point, i == 0 ? Eigen::Matrix3d::Identity() : matches[i].across,
                                i == 0 ? kEntryWeight : kMidlineWeight}),
        nullptr, points[i].data());
  for (size_t i = 0; i + 1 < points.size(); ++i)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<KeepSpacing, 1, 3, 3>(
                                 new KeepSpacing{spacing_mm, kSpacingWeight}),
                             nullptr, points[i].data(), points[i + 1].data());
  for (size_t i = 1; i + 1 < points.size(); ++i)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LimitBend, 1, 3, 3, 3>(
                                 new LimitBend{min_cosine, bend_weight}),
                             nullptr, points[i - 1].data(), points[i].data(), points[i + 1].data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 200;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
}

}  // namespace

FollowablePath fitFollowablePath(const Polyline& midline, double min_bend_radius_mm,
                                 double spacing_mm) {
  FollowablePath result;
  result.spacing_mm = spacing_mm;
  const Polyline smoothed = gaussianSmooth(resampleUniform(midline, 1.0), 3.0);
  if (cumulativeArcLength(smoothed).back() < 10 * spacing_mm)
    throw std::invalid_argument("path is too short to fit (under 10 spacings)");
  // Coarse to fine: widening a hairpin moves many points together, which a coarse chain of
  // points does in few iterations; each finer level starts from the coarser answer.
  Polyline points;
  for (double level_mm = std::max(32.0, spacing_mm); level_mm >= spacing_mm - 1e-9; level_mm *= 0.5) {
    const Polyline target = resampleUniform(smoothed, level_mm);
    // Round the coarse corners before refining, or each becomes one sharp fine vertex.
    points = points.empty() ? target : gaussianSmooth(resampleUniform(points, level_mm), 2.0);
    const double min_cosine = std::cos(level_mm / min_bend_radius_mm);
    for (double weight = 1e2; weight <= 1e6; weight *= 10.0) {
      solveWithBendWeight(points, smoothed, level_mm, min_cosine, weight);
      if (minTurnRadius(points, level_mm) >= 0.99 * min_bend_radius_mm) break;
    }
  }
  const Polyline target = resampleUniform(smoothed, spacing_mm);
  result.points = points;  // already evenly spaced to within the spacing weight
  result.min_bend_radius_mm = minTurnRadius(result.points, spacing_mm);
  double sum_squares = 0.0;
  for (const auto& p : result.points) {
    const double d = distanceToPolyline(p, target);
    result.max_deviation_mm = std::max(result.max_deviation_mm, d);
    sum_squares += d * d;
  }
  result.rms_deviation_mm = std::sqrt(sum_squares / result.points.size());
  return result;
}

CurvatureCurve curvatureCurveThrough(const Polyline& p, double spacing_mm,
                                     const Eigen::Vector3d& up) {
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
  Pose start{p.front(), Eigen::Quaterniond(frame)};
  return CurvatureCurve(start, spacing_mm, std::move(knots));
}

}  // namespace flexnav
