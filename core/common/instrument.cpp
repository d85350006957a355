#include "core/common/instrument.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace flexnav {

std::vector<int> InstrumentConfig::sensorIds() const {
  std::vector<int> ids;
  for (const SensorMount& s : sensors) ids.push_back(s.id);
  return ids;
}

std::vector<double> InstrumentConfig::sensorArcs_mm() const {
  std::vector<double> arcs;
  arcs.reserve(sensors.size());
  for (const auto& s : sensors) arcs.push_back(s.arc_mm);
  return arcs;
}

std::vector<Eigen::Vector3d> InstrumentConfig::straightSensorPositions_mm() const {
  std::vector<Eigen::Vector3d> points;
  for (double arc : sensorArcs_mm()) points.emplace_back(arc, 0.0, 0.0);
  return points;
}

namespace {

void fail(const std::string& what) { throw std::invalid_argument("instrument config: " + what); }

bool isUnitQuaternion(const Eigen::Quaterniond& q) {
  const double n = q.coeffs().norm();
  return std::isfinite(n) && std::abs(n - 1.0) < 1e-3;
}

}  // namespace

void validateInstrument(const InstrumentConfig& config) {
  if (!(std::isfinite(config.length_mm) && config.length_mm > 0.0))
    fail("length_mm must be a positive number");
  if (!(std::isfinite(config.diameter_mm) && config.diameter_mm > 0.0))
    fail("diameter_mm must be a positive number");
  if (config.sensors.empty()) fail("no sensors: 'sensors' needs at least one entry");
  std::set<int> ids;
  double previous_arc = -1.0;
  for (const auto& s : config.sensors) {
    const std::string where = "sensor " + std::to_string(s.id) + ": ";
    if (!ids.insert(s.id).second) fail(where + "duplicate id");
    if (!std::isfinite(s.arc_mm) || s.arc_mm < 0.0 || s.arc_mm > config.length_mm)
      fail(where + "arc_mm " + std::to_string(s.arc_mm) + " is outside the instrument [0, " +
           std::to_string(config.length_mm) + "]");
    if (s.arc_mm <= previous_arc)
      fail(where + "arc_mm values must be strictly increasing from proximal to distal");
    if (!isUnitQuaternion(s.sensor_to_segment))
      fail(where + "sensor_to_segment is not a unit quaternion (w, x, y, z)");
    previous_arc = s.arc_mm;
  }
  if (!config.base.position_mm.allFinite()) fail("base position_mm is not finite");
  if (!isUnitQuaternion(config.base.orientation))
    fail("base orientation_wxyz is not a unit quaternion");
}

InstrumentConfig makeUniformChain(const std::string& name, double length_mm, double diameter_mm,
                                  int count, double spacing_mm, double tip_margin_mm) {
  InstrumentConfig config;
  config.name = name;
  config.length_mm = length_mm;
  config.diameter_mm = diameter_mm;
  const double first_arc = length_mm - tip_margin_mm - spacing_mm * (count - 1);
  for (int i = 0; i < count; ++i) config.sensors.push_back({i, first_arc + spacing_mm * i, Eigen::Quaterniond::Identity()});
  validateInstrument(config);
  return config;
}

}  // namespace flexnav
