#include "core/shape/centreline_poses.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexnav {

Eigen::Matrix4d centrelinePose(const std::vector<CentrelineSample>& centreline, double arc_mm,
                               const Eigen::Vector3d& position_mm) {
  // Samples lie every few mm: the nearest one's frame is the sensor's to well under a degree.
  const auto nearest = std::min_element(centreline.begin(), centreline.end(), [arc_mm](const auto& a, const auto& b) {
    return std::abs(a.arc_mm - arc_mm) < std::abs(b.arc_mm - arc_mm);
  });
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = nearest->frame;
  m.block<3, 1>(0, 3) = position_mm;
  return m;
}

std::vector<Eigen::Matrix4d> sensorPoses(const InstrumentShape& shape, const std::vector<double>& sensor_arcs_mm) {
  if (shape.centreline.empty() || shape.sensor_positions_mm.size() != sensor_arcs_mm.size())
    throw std::invalid_argument("a shape without its centreline or with another number of sensors");
  std::vector<Eigen::Matrix4d> poses;
  poses.reserve(sensor_arcs_mm.size());
  for (size_t i = 0; i < sensor_arcs_mm.size(); ++i)
    poses.push_back(centrelinePose(shape.centreline, sensor_arcs_mm[i], shape.sensor_positions_mm[i]));
  return poses;
}

Eigen::Matrix4d basePose(const InstrumentShape& shape) {
  if (shape.centreline.empty()) throw std::invalid_argument("a shape without its centreline");
  return centrelinePose(shape.centreline, shape.centreline.front().arc_mm, shape.centreline.front().position_mm);
}

}  // namespace flexnav
