#pragma once
// Physical honesty checks of a simulation with error-free sensors, shared by the simulator's
// tests: the gyroscope integrated from the true start orientation, the accelerometer integrated
// twice from the true start position and velocity, both against the truth.
#include <algorithm>
#include <cmath>

#include "core/common/units.h"
#include "core/geometry/polyline.h"
#include "core/sim/chain_simulator.h"

namespace flexnav::testing {

/// An 800 mm path that bends both ways in two planes.
inline Polyline wavyPath() {
  Polyline p;
  for (double u = 0.0; u <= 800.0; u += 1.0) p.emplace_back(u, 60.0 * std::sin(u / 80.0), 30.0 * std::sin(u / 120.0));
  return p;
}

/// Error-free sensors at `rate_hz`, the truth centreline every 0.5 s.
inline SimulationSettings ideal(double rate_hz) {
  SimulationSettings s;
  s.rate_hz = rate_hz;
  s.mems = MemsSpec::ideal();
  s.centreline_every_s = 0.5;
  return s;
}

/// Worst angle (deg) over the run between the integrated gyroscope and the true orientation.
inline double worstGyroIntegrationError_deg(const SimulationResult& r, size_t sensors, double rate_hz) {
  double worst = 0.0;
  for (size_t i = 0; i < sensors; ++i) {
    Eigen::Quaterniond q = r.poses[i].sensor_to_world.orientation;
    for (size_t n = 1; n * sensors + i < r.imu.size(); ++n) {
      const Eigen::Vector3d w = 0.5 * (r.imu[(n - 1) * sensors + i].gyro_radps + r.imu[n * sensors + i].gyro_radps);
      const double angle = w.norm() / rate_hz;
      if (angle > 0.0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()))).normalized();
      worst = std::max(worst, q.angularDistance(r.poses[n * sensors + i].sensor_to_world.orientation));
    }
  }
  return worst * kRadToDeg;
}

/// Worst position error (mm) of the accelerometer (turned to world by the true orientation, less
/// gravity) integrated twice over windows of `window_s`, each from the true position and velocity
/// (the velocity from the truth's central difference).
inline double worstDoubleIntegrationError_mm(const SimulationResult& r, size_t sensors, double rate_hz, double window_s) {
  const size_t times = r.imu.size() / sensors, window = static_cast<size_t>(window_s * rate_hz);
  const double dt = 1.0 / rate_hz;
  auto position = [&](size_t n, size_t i) { return r.poses[n * sensors + i].sensor_to_world.position_mm; };
  auto acceleration_mm = [&](size_t n, size_t i) -> Eigen::Vector3d {
    const ImuSample& s = r.imu[n * sensors + i];
    return kMmPerM * (r.poses[n * sensors + i].sensor_to_world.orientation * s.accel_mps2 -
                      Eigen::Vector3d(0, 0, kStandardGravity_mps2));
  };
  double worst = 0.0;
  for (size_t start = 1; start + window < times; start += window)
    for (size_t i = 0; i < sensors; ++i) {
      Eigen::Vector3d p = position(start, i);
      Eigen::Vector3d v = (position(start + 1, i) - position(start - 1, i)) / (2.0 * dt);
      for (size_t n = start; n < start + window; ++n) {
        // Trapezoidal velocity, so that constant jerk integrates to second order.
        const Eigen::Vector3d v_next = v + 0.5 * dt * (acceleration_mm(n, i) + acceleration_mm(n + 1, i));
        p += 0.5 * dt * (v + v_next);
        v = v_next;
        worst = std::max(worst, (p - position(n + 1, i)).norm());
      }
    }
  return worst;
}

}  // namespace flexnav::testing
