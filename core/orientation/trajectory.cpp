#include "core/orientation/trajectory.h"

#include <algorithm>
#include <stdexcept>

#include "core/common/units.h"
#include "core/orientation/ahrs.h"
#include "core/orientation/orientation_paper.h"

namespace flexnav {

std::vector<TrajectoryPoint> integrateTrajectory(const std::vector<ImuSample>& samples, TrajectoryMethod method,
                                                 int still_samples, const Eigen::Vector3d& start_mm) {
  if (samples.size() < 2) throw std::invalid_argument("a trajectory needs at least 2 samples");
  const int n = std::clamp(still_samples, 1, static_cast<int>(samples.size()));
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero();  // eq. 2, in the sensor frame at the start
  for (int i = 0; i < n; ++i) a0 += samples[i].accel_mps2 / n;

  Eigen::Matrix3d o = Eigen::Matrix3d::Identity();  // eq. 4: O_0 = I
  Ahrs ahrs;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond start_to_enu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), r = start_mm / kMmPerM;  // m/s, m
  std::vector<TrajectoryPoint> out = {{samples[0].t_s, start_mm, true}};
  for (size_t i = 0; i < samples.size(); ++i) {
    const double period = samplePeriod_s(samples, i);
    bool rest = false;
    if (method == TrajectoryMethod::kPaper) {
      if (i > 0) o = paperStep(o, samples[i].gyro_radps, period);
    } else if (method == TrajectoryMethod::kExactGyro) {
      if (i > 0) q = integrateRate(q, samples[i].gyro_radps, period);
      o = q.toRotationMatrix();
    } else {
      ahrs.update(samples[i].gyro_radps, samples[i].accel_mps2, samples[i].mag_uT, period);
      if (i == 0) start_to_enu = ahrs.orientation();
      o = (start_to_enu.conjugate() * ahrs.orientation()).toRotationMatrix();  // relative to the start
      rest = ahrs.atRest();
    }
    if (i == 0) continue;
    const Eigen::Vector3d g = o.transpose() * a0;       // eq. 5
    const Eigen::Vector3d d = samples[i].accel_mps2 - g;  // eq. 6
    const Eigen::Vector3d f = o * d;                    // eq. 7
    v += f * period;                                    // eq. 8
    if (rest) v.setZero();                              // zero-velocity update
    r += v * period;                                    // eq. 9
    out.push_back({samples[i].t_s, r * kMmPerM, rest});
  }
  return out;
}

double endDistance_mm(const std::vector<TrajectoryPoint>& points) {
  return points.empty() ? 0.0 : (points.back().position_mm - points.front().position_mm).norm();
}

}  // namespace flexnav
