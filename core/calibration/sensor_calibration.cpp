#include "core/calibration/sensor_calibration.h"

#include <stdexcept>
#include <string>

namespace flexnav {

namespace {

bool isIdentity(const EllipsoidCalibration& c) {
  return c.offset.isZero(0.0) && c.matrix.isIdentity(0.0);
}

}  // namespace

bool changesSamples(const std::map<int, SensorCalibration>& calibration) {
  for (const auto& [id, c] : calibration)
    if (!isIdentity(c.accel) || !isIdentity(c.mag) || !c.gyro_bias_radps.isZero(0.0) || !c.gyro_matrix.isIdentity(0.0))
      return true;
  return false;
}

std::map<int, std::vector<ImuSample>> applyCalibration(const std::map<int, SensorCalibration>& calibration,
                                                       std::map<int, std::vector<ImuSample>> samples) {
  for (auto& [id, list] : samples) {
    const auto found = calibration.find(id);
    if (found == calibration.end()) throw std::invalid_argument("sensor " + std::to_string(id) + " has no calibration");
    for (ImuSample& s : list) s = found->second.apply(s);
  }
  return samples;
}

}  // namespace flexnav
