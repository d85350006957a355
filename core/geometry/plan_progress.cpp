#include "core/geometry/plan_progress.h"

#include <stdexcept>

namespace flexnav {

PlanProgress planProgress(const Polyline& plan, const Polyline& instrument) {
  if (plan.size() < 2) throw std::invalid_argument("a plan needs at least 2 points");
  if (instrument.empty()) throw std::invalid_argument("no instrument points");
  const std::vector<double> arcs = cumulativeArcLength(plan);
  PlanProgress progress;
  progress.plan_length_mm = arcs.back();
  for (const Eigen::Vector3d& p : instrument) {
    const NearestOnPolyline nearest = nearestOnPolyline(p, plan, arcs);
    progress.distance_mm.push_back(nearest.distance);
    progress.plan_arc_mm.push_back(nearest.arc);
  }
  progress.tip_distance_mm = progress.distance_mm.back();
  progress.tip_plan_arc_mm = progress.plan_arc_mm.back();
  progress.remaining_mm = progress.plan_length_mm - progress.tip_plan_arc_mm;
  return progress;
}

}  // namespace flexnav
