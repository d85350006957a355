#include "core/geometry/polyline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexnav {

std::vector<double> cumulativeArcLength(const Polyline& points) {
  std::vector<double> arc(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i) arc[i] = arc[i - 1] + (points[i] - points[i - 1]).norm();
  return arc;
}

double distanceToPolyline(const Eigen::Vector3d& point, const Polyline& line) {
  return nearestOnPolyline(point, line, cumulativeArcLength(line)).distance;
}

NearestOnPolyline nearestOnPolyline(const Eigen::Vector3d& point, const Polyline& line, const std::vector<double>& arcs) {
  NearestOnPolyline best;
  if (line.size() == 1) return {(point - line.front()).norm(), 0.0};
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d d = line[i + 1] - line[i];
    const double f = std::clamp((point - line[i]).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    const double distance = (line[i] + f * d - point).norm();
    if (distance < best.distance) best = {distance, arcs[i] + f * (arcs[i + 1] - arcs[i])};
  }
  return best;
}

Polyline resampleUniform(const Polyline& points, double spacing) {
  if (points.size() < 2) throw std::invalid_argument("polyline needs at least 2 points");
  const std::vector<double> arc = cumulativeArcLength(points);
  const double total = arc.back();
  if (!(total > 0.0) || !(spacing > 0.0))
    throw std::invalid_argument("polyline has zero length or the spacing is not positive");
  Polyline out;
  size_t segment = 1;
  const int count = static_cast<int>(std::floor(total / spacing + 1e-9));
  for (int i = 0; i <= count; ++i) {
    const double s = i * spacing;
    while (segment + 1 < points.size() && arc[segment] < s) ++segment;
    const double span = arc[segment] - arc[segment - 1];
    const double f = span > 0.0 ? (s - arc[segment - 1]) / span : 0.0;
    out.push_back(points[segment - 1] + f * (points[segment] - points[segment - 1]));
  }
  if (total - count * spacing > 1e-9 * total) out.push_back(points.back());
  return out;
}

Polyline everyNthPoint(const Polyline& points, size_t n) {
  Polyline picked;
  for (size_t i = 0; i < points.size(); i += std::max<size_t>(1, n)) picked.push_back(points[i]);
  return picked;
}

}  // namespace flexnav
