#include "io/files/shape_plus_sequence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/files/text_format.h"

namespace flexnav {

namespace {

Eigen::Matrix4d poseMatrix(const Eigen::Matrix3d& frame, const Eigen::Vector3d& position_mm) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = frame;
  m.block<3, 1>(0, 3) = position_mm;
  return m;
}

// The centreline's frame at the sample nearest `arc_mm` (samples every few mm).
const Eigen::Matrix3d& frameAt(const std::vector<CentrelineSample>& centreline, double arc_mm) {
  const auto nearest = std::min_element(centreline.begin(), centreline.end(), [arc_mm](const auto& a, const auto& b) {
    return std::abs(a.arc_mm - arc_mm) < std::abs(b.arc_mm - arc_mm);
  });
  return nearest->frame;
}

}  // namespace

PlusSequence plusSequenceOfShapes(const std::vector<TimedShape>& shapes, const std::vector<double>& sensor_arcs_mm) {
  PlusSequence s;
  auto& base = s.transforms["BaseToTracker"];
  std::vector<std::vector<std::optional<Eigen::Matrix4d>>*> sensors;
  for (size_t i = 0; i < sensor_arcs_mm.size(); ++i) sensors.push_back(&s.transforms[formatted("Sensor%02zuToTracker", i)]);
  for (const TimedShape& shape : shapes) {
    const auto& centreline = shape.shape.centreline;
    if (centreline.empty() || shape.shape.sensor_positions_mm.size() != sensor_arcs_mm.size())
      throw std::invalid_argument("a shape without its centreline or with another number of sensors");
    s.timestamps_s.push_back(shape.t_s);
    base.push_back(poseMatrix(centreline.front().frame, centreline.front().position_mm));
    for (size_t i = 0; i < sensor_arcs_mm.size(); ++i)
      sensors[i]->push_back(poseMatrix(frameAt(centreline, sensor_arcs_mm[i]), shape.shape.sensor_positions_mm[i]));
  }
  return s;
}

}  // namespace flexnav
