#pragma once
// A magnetometer that goes wrong part-way through a recording, as the field tests break it.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/samples.h"

namespace flexnav::testing {

/// From `from_s` on the magnetometer reads `kind`: "magnet 30 uT" or "magnet 200 uT" (fixed to
/// the sensor), "stuck" (its last reading before, for ever), "saturated" (a magnet of 10 mT
/// holding two axes at the AK09916's range's end, 4912 uT), "vanished" (zero).
inline void breakMagnetometer(std::vector<ImuSample>& samples, const std::string& kind, double from_s = 10.0) {
  const Eigen::Vector3d along = Eigen::Vector3d(0.6, -0.3, 0.74).normalized();
  Eigen::Vector3d held = Eigen::Vector3d::Zero();
  for (ImuSample& s : samples) {
    if (s.t_s < from_s) {
      held = s.mag_uT;
      continue;
    }
    if (kind == "magnet 30 uT") s.mag_uT += 30.0 * along;
    if (kind == "magnet 200 uT") s.mag_uT += 200.0 * along;
    if (kind == "stuck") s.mag_uT = held;
    if (kind == "saturated") s.mag_uT = (s.mag_uT + 10000.0 * along).cwiseMin(4912.0).cwiseMax(-4912.0);
    if (kind == "vanished") s.mag_uT.setZero();
  }
}

}  // namespace flexnav::testing
