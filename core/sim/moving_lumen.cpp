#include "core/sim/moving_lumen.h"

#include "core/geometry/polyline.h"

namespace flexnav {

namespace {

constexpr double kPathSpacing_mm = 2.0;  // the midline against which each point finds its place

Polyline sampled(const CurvatureCurve& path) {
  Polyline line;
  for (double arc = 0.0; arc < path.length_mm(); arc += kPathSpacing_mm) line.push_back(path.frameAt(arc).position_mm);
  line.push_back(path.frameAt(path.length_mm()).position_mm);
  return line;
}

}  // namespace

MovingLumen::MovingLumen(const LoopFormingInsertionMotion& loop, std::vector<Eigen::Vector3f> rest_points)
    : loop_(loop), rest_(std::move(rest_points)) {
  const Polyline path = sampled(loop.path());
  const std::vector<double> arcs = cumulativeArcLength(path);
  const LoopFormation& l = loop.loop();
  for (size_t i = 0; i < rest_.size(); ++i) {
    const double arc = nearestOnPolyline(rest_[i].cast<double>(), path, arcs).arc;
    if (arc > l.from_mm && arc < l.to_mm) moving_.push_back({i, arc});
  }
}

std::vector<Eigen::Vector3f> MovingLumen::pointsAt(double t_s) const {
  std::vector<Eigen::Vector3f> points = rest_;
  for (const MovingPoint& m : moving_) points[m.index] = (loop_.lumenMotion(t_s, m.path_arc_mm) * rest_[m.index].cast<double>()).cast<float>();
  return points;
}

}  // namespace flexnav
