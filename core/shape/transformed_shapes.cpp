#include "core/shape/transformed_shapes.h"

namespace flexnav {

std::vector<TimedShape> transformedShapes(std::vector<TimedShape> shapes, const Eigen::Isometry3d& a_to_b) {
  for (TimedShape& s : shapes) {
    for (CentrelineSample& p : s.shape.centreline) {
      p.position_mm = a_to_b * p.position_mm;
      p.frame = a_to_b.linear() * p.frame;
    }
    for (Eigen::Vector3d& p : s.shape.sensor_positions_mm) p = a_to_b * p;
  }
  return shapes;
}

std::vector<TruthCentreline> transformedCentrelines(std::vector<TruthCentreline> truth, const Eigen::Isometry3d& a_to_b) {
  for (TruthCentreline& c : truth)
    for (CentrelinePoint& p : c.points) p.position_mm = a_to_b * p.position_mm;
  return truth;
}

}  // namespace flexnav
