#include "core/sim/sensor_disturbances.h"

#include <cmath>

#include "core/common/units.h"

namespace flexnav {

void addAttachedMagnet(SensorRecording& r, double from_s, const Eigen::Vector3d& offset_uT) {
  for (ImuSample& s : r.samples)
    if (s.t_s >= from_s) s.mag_uT += offset_uT;
}

Eigen::Vector3d dipoleField_uT(const Eigen::Vector3d& moment_Am2, const Eigen::Vector3d& offset_m) {
  constexpr double kMu0Over4Pi_uT_m_per_A = 0.1;  // 1e-7 T m / A
  const double d = offset_m.norm();
  const Eigen::Vector3d u = offset_m / d;
  return kMu0Over4Pi_uT_m_per_A * (3.0 * moment_Am2.dot(u) * u - moment_Am2) / (d * d * d);
}

void addPassedMagnet(SensorRecording& r, const PassedMagnet& m) {
  for (size_t i = 0; i < r.samples.size(); ++i) {
    const double along_m = m.speed_mps * (r.samples[i].t_s - m.closest_s);
    const Eigen::Vector3d from_magnet = along_m * m.path_world - m.distance_m * m.towards_magnet_world;
    r.samples[i].mag_uT += r.truth[i].conjugate() * dipoleField_uT(m.moment_Am2, from_magnet);
  }
}

void addVibration(SensorRecording& r, const Vibration& v) {
  const Eigen::Vector3d across = v.axis_sensor.unitOrthogonal();
  for (ImuSample& s : r.samples) {
    if (s.t_s < v.from_s || s.t_s > v.to_s) continue;
    const double phase = 2.0 * kPi * v.frequency_hz * s.t_s;
    s.accel_mps2 += v.accel_mps2 * std::sin(phase) * v.axis_sensor;
    s.gyro_radps += v.rate_radps * std::cos(phase) * across;
  }
}

}  // namespace flexnav
