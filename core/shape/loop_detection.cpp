#include "core/shape/loop_detection.h"

#include <algorithm>
#include <cmath>

#include "core/common/units.h"

namespace flexnav {

namespace {

using Point2 = Eigen::Vector2d;

double cross2(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segmentsCross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  return d1 * d2 < 0.0 && d3 * d4 < 0.0;
}

std::vector<Point2> project(const std::vector<CentrelineSample>& line, int axis) {
  std::vector<Point2> p;
  for (const auto& s : line) p.emplace_back(s.position_mm[(axis + 1) % 3], s.position_mm[(axis + 2) % 3]);
  return p;
}

// Signed turning (rad) of the projected polyline up to each vertex, so any stretch's is a difference.
// Where the shaft runs nearly along the view axis its projected direction means nothing: no turn.
std::vector<double> cumulativeTurning(const std::vector<Point2>& p, const std::vector<CentrelineSample>& line) {
  auto visible = [&](size_t k) {
    return (p[k + 1] - p[k]).norm() > 0.3 * (line[k + 1].position_mm - line[k].position_mm).norm();
  };
  std::vector<double> total(p.size(), 0.0);
  for (size_t k = 1; k + 1 < p.size(); ++k) {
    const Point2 a = p[k] - p[k - 1], b = p[k + 1] - p[k];
    const bool defined = visible(k - 1) && visible(k) && a.norm() > 1e-9;
    total[k] = total[k - 1] + (defined ? std::atan2(cross2(a, b), a.dot(b)) : 0.0);
  }
  if (p.size() > 1) total.back() = total[p.size() - 2];
  return total;
}

void findInView(const std::vector<CentrelineSample>& line, int axis, const LoopDetectionSettings& settings,
                std::vector<LoopEvent>& events) {
  const std::vector<Point2> p = project(line, axis);
  const std::string view(1, "xyz"[axis]);
  const std::vector<double> turned = cumulativeTurning(p, line);
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    for (size_t j = i + 2; j + 1 < p.size(); ++j) {
      const double span = line[j + 1].arc_mm - line[i].arc_mm;
      if (span > settings.window_mm) break;
      const double turning = (turned[j] - turned[i]) * kRadToDeg;  // between segments i and j
      // A closed loop in the view turns by 360 deg less the crossing's angle, so at least 180.
      const bool crossing = line[j].arc_mm - line[i + 1].arc_mm >= settings.min_separation_mm &&
                            std::abs(turning) >= 180.0 && segmentsCross(p[i], p[i + 1], p[j], p[j + 1]);
      if (crossing || std::abs(turning) >= settings.min_turning_deg)
        events.push_back({line[i].arc_mm, line[j + 1].arc_mm, turning, crossing, view});
    }
  }
}

// Keeps the longest of overlapping events.
std::vector<LoopEvent> mergeOverlapping(std::vector<LoopEvent> events) {
  std::sort(events.begin(), events.end(), [](const LoopEvent& a, const LoopEvent& b) {
    return a.arc_to_mm - a.arc_from_mm > b.arc_to_mm - b.arc_from_mm;
  });
  std::vector<LoopEvent> kept;
  for (const LoopEvent& e : events) {
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&e](const LoopEvent& k) {
      return e.arc_from_mm < k.arc_to_mm && k.arc_from_mm < e.arc_to_mm;
    });
    if (!overlaps) kept.push_back(e);
  }
  std::sort(kept.begin(), kept.end(), [](const LoopEvent& a, const LoopEvent& b) { return a.arc_from_mm < b.arc_from_mm; });
  return kept;
}

}  // namespace

std::vector<LoopEvent> detectLoops(const std::vector<CentrelineSample>& centreline, const LoopDetectionSettings& settings) {
  std::vector<LoopEvent> events;
  for (int axis = 0; axis < 3; ++axis) findInView(centreline, axis, settings, events);
  return mergeOverlapping(std::move(events));
}

}  // namespace flexnav
