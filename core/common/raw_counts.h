#pragma once
// Raw int16 counts of a 9-axis MEMS sensor and their physical units. One count is one LSB of
// the sensor's output, so physical = counts * lsb, counts = round(physical / lsb).
#include <algorithm>
#include <array>
#include <cmath>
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

// A count this close to the int16 ends is a clipped reading: real parts hold at 32767, the
// simulator's ICM-20948 at its 500 dps and 2 g full scales (32750 and 32767 counts).
inline constexpr int kClippedCounts = 32700;

/// Whether the accelerometer or gyroscope of `sample` (physical units, uncalibrated) reads at its range's end.
inline bool readsClipped(const ImuSample& sample, const RawScale& scale) {
  const double limit_accel = kClippedCounts * scale.accel_mps2_per_count;
  const double limit_gyro = kClippedCounts * scale.gyro_radps_per_count;
  return sample.accel_mps2.cwiseAbs().maxCoeff() >= limit_accel || sample.gyro_radps.cwiseAbs().maxCoeff() >= limit_gyro;
}

inline ImuSample physicalSample(const RawCounts& c, const RawScale& scale, double t_s, int sensor) {
  ImuSample s;
  s.t_s = t_s;
  s.sensor = sensor;
  s.accel_mps2 = scale.accel_mps2_per_count * Eigen::Vector3d(c[0], c[1], c[2]);
  s.gyro_radps = scale.gyro_radps_per_count * Eigen::Vector3d(c[3], c[4], c[5]);
  s.mag_uT = scale.mag_uT_per_count * Eigen::Vector3d(c[6], c[7], c[8]);
  s.clipped = readsClipped(s, scale);
  return s;
}

/// The count a sensor sends for `value`: the nearest, held at the int16 range as a saturating sensor does.
inline std::int16_t countOf(double value, double lsb) {
  return static_cast<std::int16_t>(std::clamp(std::round(value / lsb), -32768.0, 32767.0));
}

/// The counts a sensor sends for `sample` (physical units).
inline RawCounts rawCountsOf(const ImuSample& sample, const RawScale& scale) {
  RawCounts c;
  const Eigen::Vector3d* triads[3] = {&sample.accel_mps2, &sample.gyro_radps, &sample.mag_uT};
  const double lsb[3] = {scale.accel_mps2_per_count, scale.gyro_radps_per_count, scale.mag_uT_per_count};
  for (int t = 0; t < 3; ++t)
    for (int a = 0; a < 3; ++a)
      c[3 * t + a] = countOf((*triads[t])[a], lsb[t]);
  return c;
}

}  // namespace flexnav
