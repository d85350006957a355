#pragma once
// The fields a sensor sees, in the ENU world frame (x east, y north, z up): gravity and the Earth's
// field, plus the fields of magnets near the instrument (a steel tray, a table's motor, a magnetised
// tool: point dipoles, whose field falls with the cube of the distance).
#include <vector>

#include <Eigen/Core>

#include "core/common/units.h"

namespace flexnav {

struct MagneticDipole {
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Am2 = Eigen::Vector3d::Zero();

  /// Its field at `at_mm`, uT; zero within 1 mm of it (no sensor gets that close to a magnet).
  Eigen::Vector3d fieldAt_uT(const Eigen::Vector3d& at_mm) const;
};

struct EarthModel {
  double gravity_mps2 = kStandardGravity_mps2;
  double field_uT = 50.0;   // total intensity, mid-latitude Europe
  double dip_deg = 65.0;    // inclination, positive = field points below the horizon
  std::vector<MagneticDipole> magnets;  // none: the Earth's field alone, the same everywhere

  Eigen::Vector3d gravityWorld_mps2() const { return {0.0, 0.0, -gravity_mps2}; }
  /// The Earth's own field, the same everywhere.
  Eigen::Vector3d fieldWorld_uT() const {
    const double dip = dip_deg * kDegToRad;
    return field_uT * Eigen::Vector3d(0.0, std::cos(dip), -std::sin(dip));
  }
  /// The Earth's field and the magnets' at `at_mm`.
  Eigen::Vector3d fieldAt_uT(const Eigen::Vector3d& at_mm) const {
    Eigen::Vector3d field = fieldWorld_uT();
    for (const MagneticDipole& magnet : magnets) field += magnet.fieldAt_uT(at_mm);
    return field;
  }
};

}  // namespace flexnav
