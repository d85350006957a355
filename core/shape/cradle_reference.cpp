#include "core/shape/cradle_reference.h"

#include <cmath>
#include <stdexcept>

namespace flexnav {

namespace {

// A tilt of the base frame's z this many standard errors of the sensors' mean up or less is
// taken for none (see cradleUp).
constexpr double kLevelStandardErrors = 3.0;

}  // namespace

double OrientationCorrection::headingOffset_rad() const {
  const Eigen::Quaterniond heading = tilt.conjugate() * world_side;
  return 2.0 * std::atan2(heading.z(), heading.w());
}

OrientationCorrection cradleCorrection(const Eigen::Quaterniond& measured, const Eigen::Quaterniond& expected,
                                       const Eigen::Vector3d& up) {
  OrientationCorrection c;
  c.tilt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up.normalized());
  const Eigen::Quaterniond difference = (c.tilt.conjugate() * expected * measured.conjugate()).normalized();
  // The twist of the difference about z (swing-twist decomposition): its heading part.
  Eigen::Quaterniond twist(difference.w(), 0.0, 0.0, difference.z());
  if (twist.norm() < 1e-9) twist = Eigen::Quaterniond::Identity();  // a half turn of tilt: no heading part
  if (twist.w() < 0.0) twist.coeffs() *= -1.0;                      // the same rotation, |angle| <= pi
  c.world_side = (c.tilt * twist.normalized()).normalized();
  c.sensor_side = ((c.world_side * measured).conjugate() * expected).normalized();
  return c;
}

Eigen::Vector3d cradleUp(const std::vector<Eigen::Quaterniond>& measured, const std::vector<Eigen::Quaterniond>& expected) {
  if (measured.empty() || measured.size() != expected.size())
    throw std::invalid_argument("the cradle's up needs one measured and one expected orientation per sensor");
  std::vector<Eigen::Vector3d> ups;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < measured.size(); ++i) {
    ups.push_back(expected[i] * (measured[i].conjugate() * Eigen::Vector3d::UnitZ()));
    sum += ups.back();
  }
  const Eigen::Vector3d up = sum.normalized();
  double scatter_sq = 0.0;
  for (const Eigen::Vector3d& u : ups) scatter_sq += u.cross(up).squaredNorm();
  const double standard_error = std::sqrt(scatter_sq / ups.size() / ups.size());
  const double tilt = up.cross(Eigen::Vector3d::UnitZ()).norm();
  return up.z() > 0.0 && tilt < kLevelStandardErrors * standard_error ? Eigen::Vector3d::UnitZ() : up;
}

}  // namespace flexnav
