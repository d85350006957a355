#include "core/sim/earth_model.h"

namespace flexnav {

Eigen::Vector3d MagneticDipole::fieldAt_uT(const Eigen::Vector3d& at_mm) const {
  constexpr double kMu0Over4Pi = 1e-7;  // T m / A
  const Eigen::Vector3d r_m = (at_mm - position_mm) / kMmPerM;
  const double distance_m = r_m.norm();
  if (distance_m < 1e-3) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = r_m / distance_m;
  const Eigen::Vector3d field_T =
      kMu0Over4Pi * (3.0 * u * u.dot(moment_Am2) - moment_Am2) / (distance_m * distance_m * distance_m);
  return field_T * 1e6;
}

}  // namespace flexnav
