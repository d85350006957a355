#pragma once
// Raw int16 counts of a 9-axis MEMS sensor and their physical units. One count is one LSB of
// the sensor's output (core/mems_error_model.h quantises to the same LSB), so
// physical = counts * lsb, counts = round(physical / lsb).
#include <array>
#include <cstdint>

#include "core/mems_error_model.h"
#include "core/samples.h"

namespace flexnav {

using RawCounts = std::array<std::int16_t, 9>;  // ax ay az gx gy gz mx my mz, as on the wire

struct RawScale {
  double accel_mps2_per_count = 0.0;
  double gyro_radps_per_count = 0.0;
  double mag_uT_per_count = 0.0;

  static RawScale of(const MemsSpec& spec) { return {spec.accel.lsb, spec.gyro.lsb, spec.mag.lsb}; }
};

inline ImuSample physicalSample(const RawCounts& c, const RawScale& scale, double t_s, int sensor) {
  ImuSample s;
  s.t_s = t_s;
  s.sensor = sensor;
  s.accel_mps2 = scale.accel_mps2_per_count * Eigen::Vector3d(c[0], c[1], c[2]);
  s.gyro_radps = scale.gyro_radps_per_count * Eigen::Vector3d(c[3], c[4], c[5]);
  s.mag_uT = scale.mag_uT_per_count * Eigen::Vector3d(c[6], c[7], c[8]);
  return s;
}

}  // namespace flexnav
