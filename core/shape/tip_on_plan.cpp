#include "core/shape/tip_on_plan.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/plan_progress.h"
#include "core/shape/shape_error.h"

namespace flexnav {

TipOnPlan tipOnPlan(const std::vector<TimedShape>& shapes, const std::vector<TruthCentreline>& truth, const Polyline& plan) {
  TipOnPlan f;
  double sum = 0.0, true_sum = 0.0;
  for (const TimedShape& s : shapes) {
    const TruthCentreline* t = truthAt(truth, s.t_s);
    if (!t) continue;
    const double d = planProgress(plan, {s.shape.centreline.back().position_mm}).tip_distance_mm;
    const double true_d = planProgress(plan, {t->points.back().position_mm}).tip_distance_mm;
    sum += d * d;
    true_sum += true_d * true_d;
    f.tip_max_mm = std::max(f.tip_max_mm, d);
    ++f.times;
  }
  if (f.times == 0) return f;
  f.tip_rms_mm = std::sqrt(sum / f.times);
  f.true_tip_rms_mm = std::sqrt(true_sum / f.times);
  const PlanProgress last = planProgress(plan, {shapes.back().shape.centreline.back().position_mm});
  f.last_tip_mm = last.tip_distance_mm;
  f.last_along_mm = last.tip_plan_arc_mm;
  return f;
}

}  // namespace flexnav
