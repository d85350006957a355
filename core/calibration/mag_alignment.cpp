#include "core/calibration/mag_alignment.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "core/calibration/calibration_residuals.h"
#include "core/calibration/small_solve.h"
#include "core/common/units.h"

namespace flexnav {

namespace {

constexpr size_t kMinimumSamples = 50;
// Cross-axis terms of a few per cent turn the axes by a degree or two; far more is a field that
// changed during the recording (steel, a magnet), not the sensor.
constexpr double kPlausible_deg = 5.0;

}  // namespace

std::pair<double, double> dipAngle_deg(const std::vector<Eigen::Vector3d>& accel,
                                       const std::vector<Eigen::Vector3d>& mag) {
  double sum = 0.0, sum_sq = 0.0;
  for (size_t i = 0; i < accel.size(); ++i) {
    const double dip = std::asin(std::clamp(-accel[i].normalized().dot(mag[i].normalized()), -1.0, 1.0)) * kRadToDeg;
    sum += dip;
    sum_sq += dip * dip;
  }
  const double n = std::max<size_t>(accel.size(), 1);
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum_sq / n - mean * mean))};
}

MagAlignment alignMagnetometer(const std::vector<Eigen::Vector3d>& accel, const std::vector<Eigen::Vector3d>& mag) {
  MagAlignment a;
  std::tie(a.dip_deg, a.dip_std_deg) = dipAngle_deg(accel, mag);
  const size_t n = std::min(accel.size(), mag.size());
  if (n < kMinimumSamples) return a;
  double angle_axis[3] = {0.0, 0.0, 0.0}, dip = a.dip_deg * kDegToRad;
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::HuberLoss loss(0.02);  // about 1 deg of dip
  for (size_t k = 0; k < n; ++k)
    problem.AddResidualBlock(DipResidual::create(accel[k].normalized(), mag[k].normalized()), &loss, angle_axis, &dip);
  const bool converged = solvedSmallProblem(problem);
  const double angle_deg = Eigen::Vector3d(angle_axis[0], angle_axis[1], angle_axis[2]).norm() * kRadToDeg;
  if (!converged || angle_deg > kPlausible_deg) return a;
  double r[9];
  ceres::AngleAxisToRotationMatrix(angle_axis, r);  // column-major
  a.rotation = Eigen::Map<const Eigen::Matrix3d>(r);
  a.rotation_deg = angle_deg;
  std::vector<Eigen::Vector3d> turned;
  for (size_t k = 0; k < n; ++k) turned.push_back(a.rotation * mag[k]);
  std::tie(a.dip_deg, a.dip_std_deg) = dipAngle_deg(accel, turned);
  a.fitted = true;
  return a;
}

}  // namespace flexnav
