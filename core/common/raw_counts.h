#pragma once
// Raw int16 counts of a 9-axis MEMS sensor and their physical units. One count is one LSB of
// the sensor's output, so physical = counts * lsb, counts = round(physical / lsb).
#include <array>
#include <cstdint>

#include "core/common/samples.h"
#include "core/common/units.h"

namespace flexnav {

using RawCounts = std::array<std::int16_t, 9>;  // ax ay az gx gy gz mx my mz, as on the wire

// The TDK InvenSense ICM-20948 (DS-000189 rev 1.3) at FlexNav's default ranges: the scale of
// real data when an instrument config gives none, and the simulator's quantisation.
inline constexpr double kIcm20948AccelLsb_mps2 = kStandardGravity_mps2 / 16384.0;  // +-2 g, table 2
inline constexpr double kIcm20948GyroLsb_radps = kDegToRad / 65.5;                 // +-500 dps, table 1
inline constexpr double kIcm20948MagLsb_uT = 0.15;                                 // AK09916, table 3

struct RawScale {
  double accel_mps2_per_count = 0.0;
  double gyro_radps_per_count = 0.0;
  double mag_uT_per_count = 0.0;

  static RawScale icm20948() { return {kIcm20948AccelLsb_mps2, kIcm20948GyroLsb_radps, kIcm20948MagLsb_uT}; }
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
