#include "core/orientation/orientation_paper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexnav {

Eigen::Quaterniond alignToEnu(const Eigen::Vector3d& accel, const Eigen::Vector3d& mag) {
  const Eigen::Vector3d up = accel.normalized();
  const Eigen::Vector3d east = mag.cross(up).normalized();  // B x up points east for any dip
  const Eigen::Vector3d north = up.cross(east);
  Eigen::Matrix3d sensor_to_enu;  // rows: the ENU axes seen in the sensor frame
  sensor_to_enu.row(0) = east.transpose();
  sensor_to_enu.row(1) = north.transpose();
  sensor_to_enu.row(2) = up.transpose();
  return Eigen::Quaterniond(sensor_to_enu).normalized();
}

Eigen::Matrix3d paperStep(const Eigen::Matrix3d& previous, const Eigen::Vector3d& w, double period_s) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(w.z() * period_s, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(w.y() * period_s, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(w.x() * period_s, Eigen::Vector3d::UnitX())).toRotationMatrix();
  return previous * r;
}

Eigen::Quaterniond integrateRate(const Eigen::Quaterniond& previous, const Eigen::Vector3d& w, double period_s) {
  const double angle = w.norm() * period_s;
  if (angle < 1e-12) return previous;
  return (previous * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / w.norm()))).normalized();
}

std::vector<Eigen::Quaterniond> paperOrientation(const std::vector<ImuSample>& samples, int still_samples) {
  if (samples.size() < 2) throw std::invalid_argument("orientation needs at least 2 samples");
  const int n = std::clamp(still_samples, 1, static_cast<int>(samples.size()));
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero(), m0 = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {  // eq. 2 (and the same mean for the field)
    a0 += samples[i].accel_mps2 / n;
    m0 += samples[i].mag_uT / n;
  }
  Eigen::Matrix3d o = alignToEnu(a0, m0).toRotationMatrix();
  std::vector<Eigen::Quaterniond> out = {Eigen::Quaterniond(o)};
  for (size_t i = 1; i < samples.size(); ++i) {
    o = paperStep(o, samples[i].gyro_radps, samplePeriod_s(samples, i));
    out.push_back(Eigen::Quaterniond(o).normalized());
  }
  return out;
}

}  // namespace flexnav
