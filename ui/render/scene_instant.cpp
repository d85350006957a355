#include "ui/render/scene_instant.h"

#include <Eigen/Geometry>

#include "core/geometry/plan_progress.h"
#include "core/shape/loop_detection.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_trust_report.h"
#include "io/files/text_format.h"

namespace flexnav {

SceneInstant sceneInstant(const TimedShape& shape, const NamedTransform& shape_to_model, const Polyline& plan,
                          const TruthCentreline* truth, bool tracked_base, const std::optional<FormingLoop>& forming) {
  const Eigen::Affine3d to_model(shape_to_model.matrix);
  SceneInstant instant;
  for (const auto& p : shape.shape.centreline) instant.centreline_mm.push_back(to_model * p.position_mm);
  for (const auto& p : shape.shape.sensor_positions_mm) instant.sensors_mm.push_back(to_model * p);
  instant.caption = formatted("FlexNav  t = %6.2f s", shape.t_s);
  if (tracked_base) instant.caption += formatted("   inserted %.0f mm", shape.depth_mm);
  if (truth) {
    for (const auto& p : truth->points) instant.reference_mm.push_back(to_model * p.position_mm);
    instant.caption += formatted("   white: truth, %.1f mm rms", compareWithTruth({shape}, {*truth}).rms_mm);
  }
  if (plan.size() >= 2) {
    const PlanProgress tip = planProgress(plan, {instant.centreline_mm.back()});
    instant.tip_plan_arc_mm = tip.tip_plan_arc_mm;
    instant.caption += formatted("\ntip %.1f mm off the plan, %.0f mm along, %.0f mm to go", tip.tip_distance_mm,
                               tip.tip_plan_arc_mm, tip.remaining_mm);
  }
  if (!detectLoops(shape.shape.centreline).empty()) instant.caption += "   LOOP";
  if (forming)
    instant.caption += formatted("\nLOOP FORMING since %.1f s: tip lags %.0f mm", forming->began_s, forming->tip_lag_mm);
  if (!shape.quality.trusted) {  // last, so that it is the line nearest the picture's edge and never missed
    instant.caption += "\n" + describeQuality(shape.quality);
    instant.warning = true;
  }
  return instant;
}

}  // namespace flexnav
