#pragma once
// The fields a sensor sees at rest, in the ENU world frame (x east, y north, z up).
#include <Eigen/Core>

#include "core/common/units.h"

namespace flexnav {

struct EarthModel {
  double gravity_mps2 = kStandardGravity_mps2;
  double field_uT = 50.0;   // total intensity, mid-latitude Europe
  double dip_deg = 65.0;    // inclination, positive = field points below the horizon

  Eigen::Vector3d gravityWorld_mps2() const { return {0.0, 0.0, -gravity_mps2}; }
  Eigen::Vector3d fieldWorld_uT() const {
    const double dip = dip_deg * kDegToRad;
    return field_uT * Eigen::Vector3d(0.0, std::cos(dip), -std::sin(dip));
  }
};

}  // namespace flexnav
