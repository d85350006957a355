#include "core/shape/shape_loops.h"

#include <stdexcept>

namespace flexnav {

std::vector<std::optional<FormingLoop>> formingLoopsOf(const std::vector<TimedShape>& shapes,
                                                       const std::vector<double>& sensor_arcs_mm) {
  FormingLoopDetector detector;
  std::vector<std::optional<FormingLoop>> loops;
  loops.reserve(shapes.size());
  for (const TimedShape& shape : shapes) loops.push_back(detector.update(shape.t_s, shape.depth_mm, sensor_arcs_mm, shape.slips_mm));
  return loops;
}

std::vector<ShapeLoops> loopsOfShapes(const std::vector<TimedShape>& shapes, const std::vector<double>& sensor_arcs_mm) {
  const std::vector<std::optional<FormingLoop>> forming = formingLoopsOf(shapes, sensor_arcs_mm);
  std::vector<ShapeLoops> loops;
  loops.reserve(shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) loops.push_back({detectLoops(shapes[i].shape.centreline), forming[i]});
  return loops;
}

std::vector<FormingLoopSummary> formingLoopSummaries(const std::vector<TimedShape>& shapes, const std::vector<ShapeLoops>& loops) {
  if (loops.size() != shapes.size()) throw std::invalid_argument("the loops of each shape are needed");
  std::vector<FormingLoopSummary> summaries;
  for (size_t i = 0; i < shapes.size(); ++i) {
    if (!loops[i].forming) continue;
    const FormingLoop& loop = *loops[i].forming;
    if (summaries.empty() || summaries.back().began_s != loop.began_s) summaries.push_back({loop.began_s, shapes[i].t_s});
    FormingLoopSummary& s = summaries.back();
    if (loop.tip_lag_mm > s.tip_lag_mm) s.tip_lag_mm = loop.tip_lag_mm, s.arc_from_mm = loop.arc_from_mm, s.arc_to_mm = loop.arc_to_mm;
  }
  return summaries;
}

}  // namespace flexnav
