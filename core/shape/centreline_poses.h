#pragma once
// The poses a shape gives its sensors and its base, for trackers' formats (PLUS sequences,
// OpenIGTLink): the position, and the centreline's frame there (x along the shaft).
#include <vector>

#include <Eigen/Core>

#include "core/shape/shape_reconstructor.h"

namespace flexnav {

/// 4x4 pose (rotation = the centreline's frame at the sample nearest `arc_mm`, translation = `position_mm`).
Eigen::Matrix4d centrelinePose(const std::vector<CentrelineSample>& centreline, double arc_mm,
                               const Eigen::Vector3d& position_mm);

/// Every sensor's pose, in the instrument's order; `sensor_arcs_mm` one per sensor position.
/// Throws std::invalid_argument for a shape without its centreline or with another number of sensors.
std::vector<Eigen::Matrix4d> sensorPoses(const InstrumentShape& shape, const std::vector<double>& sensor_arcs_mm);

/// The base's pose: the centreline's first sample.
Eigen::Matrix4d basePose(const InstrumentShape& shape);

}  // namespace flexnav
