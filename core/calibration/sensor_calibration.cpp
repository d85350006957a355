#include "core/calibration/sensor_calibration.h"

#include <stdexcept>
#include <string>

namespace flexnav {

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
