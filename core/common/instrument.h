#pragma once
// The instrument's geometry: where each sensor sits along the shaft and how it is mounted.
#include <string>
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

struct SensorMount {
  int id = 0;
  double arc_mm = 0.0;  // distance from the proximal reference (arc 0) toward the tip
  // Sensor frame to the local instrument frame (x = tangent pointing distally).
  Eigen::Quaterniond sensor_to_segment = Eigen::Quaterniond::Identity();
};

struct InstrumentConfig {
  std::string name;
  double length_mm = 0.0;
  double diameter_mm = 0.0;
  std::vector<SensorMount> sensors;
  Pose base;  // pose of arc 0 in the world frame at start (the cradle)

  std::vector<double> sensorArcs_mm() const;
  std::vector<int> sensorIds() const;
  /// The sensors in the instrument's frame with the shaft straight along its x axis (in the cradle).
  std::vector<Eigen::Vector3d> straightSensorPositions_mm() const;
  double radius_mm() const { return 0.5 * diameter_mm; }
};

/// Throws std::invalid_argument with a message naming the first problem found:
/// no sensors, duplicate ids, unsorted arcs, an arc outside [0, length], a bad quaternion.
void validateInstrument(const InstrumentConfig& config);

/// A chain of `count` sensors `spacing_mm` apart, the last one `tip_margin_mm` before the tip.
InstrumentConfig makeUniformChain(const std::string& name, double length_mm, double diameter_mm,
                                  int count, double spacing_mm, double tip_margin_mm);

}  // namespace flexnav
