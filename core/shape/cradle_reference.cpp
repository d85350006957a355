#include "core/shape/cradle_reference.h"

#include <cmath>

namespace flexnav {

double OrientationCorrection::headingOffset_rad() const { return 2.0 * std::atan2(world_side.z(), world_side.w()); }

OrientationCorrection cradleCorrection(const Eigen::Quaterniond& measured, const Eigen::Quaterniond& expected) {
  const Eigen::Quaterniond difference = (expected * measured.conjugate()).normalized();
  // The twist of the difference about z (swing-twist decomposition): its heading part.
  Eigen::Quaterniond twist(difference.w(), 0.0, 0.0, difference.z());
  if (twist.norm() < 1e-9) twist = Eigen::Quaterniond::Identity();  // a half turn of tilt: no heading part
  if (twist.w() < 0.0) twist.coeffs() *= -1.0;                      // the same rotation, |angle| <= pi
  OrientationCorrection c;
  c.world_side = twist.normalized();
  c.sensor_side = ((c.world_side * measured).conjugate() * expected).normalized();
  return c;
}

}  // namespace flexnav
