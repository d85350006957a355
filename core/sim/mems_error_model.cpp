#include "core/sim/mems_error_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/common/raw_counts.h"
#include "core/common/units.h"

namespace flexnav {

MemsSpec MemsSpec::icm20948() {
  constexpr double g = kStandardGravity_mps2;
  MemsSpec spec;
  // Accelerometer, DS-000189 table 2: +-2 g range at 16384 LSB/g, 230 ug/sqrt(Hz),
  // sensitivity tolerance +-0.5 %, cross-axis +-2 %, zero-g offset +-25 mg (component level).
  spec.accel = {230e-6 * g, 25e-3 * g, 1e-4 /* assumed */, 0.005, 0.02, 2.0 * g, kIcm20948AccelLsb_mps2};
  // Gyroscope, table 1: +-500 dps range at 65.5 LSB/dps, 0.015 dps/sqrt(Hz), sensitivity
  // tolerance +-1.5 %, cross-axis +-2 %, initial zero-rate offset +-5 dps.
  spec.gyro = {0.015 * kDegToRad, 5.0 * kDegToRad, 2e-5 /* assumed */, 0.015, 0.02,
               500.0 * kDegToRad, kIcm20948GyroLsb_radps};
  // Magnetometer (AK09916 inside), table 3: +-4900 uT at 0.15 uT/LSB. Noise, board-level hard
  // iron (+-40 uT) and soft iron (+-3 % scale, +-2 % cross-axis) are assumed; 0.03 uT/sqrt(Hz)
  // is 0.3 uT rms at 100 Hz, twice the 0.15 uT resolution.
  spec.mag = {0.03, 40.0, 0.0, 0.03, 0.02, 4900.0, kIcm20948MagLsb_uT};
  return spec;
}

MemsSpec MemsSpec::ideal() { return {}; }

MemsSpec MemsSpec::idealQuantised() {
  const MemsSpec real = icm20948();
  MemsSpec spec;
  for (auto [ideal, from] : {std::pair{&spec.accel, real.accel}, std::pair{&spec.gyro, real.gyro}, std::pair{&spec.mag, real.mag}}) {
    ideal->lsb = from.lsb;
    ideal->full_scale = from.full_scale;
  }
  return spec;
}

TriadErrors::TriadErrors(const TriadErrorSpec& spec, std::mt19937_64& rng) : spec_(spec) {
  auto uniform = [&rng](double bound) {
    return bound > 0.0 ? std::uniform_real_distribution<double>(-bound, bound)(rng) : 0.0;
  };
  matrix_ = Eigen::Matrix3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) matrix_(r, c) += uniform(r == c ? spec.scale_bound : spec.cross_axis_bound);
  for (int i = 0; i < 3; ++i) initial_bias_[i] = uniform(spec.bias_bound);
  bias_ = initial_bias_;
}

Eigen::Vector3d TriadErrors::measure(const Eigen::Vector3d& truth, double rate_hz,
                                     std::mt19937_64& rng, bool* saturated) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double noise_sigma = spec_.noise_density * std::sqrt(rate_hz);
  const double walk_sigma = spec_.bias_random_walk / std::sqrt(rate_hz);
  Eigen::Vector3d out = matrix_ * truth + bias_;
  for (int i = 0; i < 3; ++i) {
    if (noise_sigma > 0.0) out[i] += noise_sigma * normal(rng);
    if (walk_sigma > 0.0) bias_[i] += walk_sigma * normal(rng);
  }
  for (int i = 0; i < 3; ++i) {
    if (spec_.full_scale > 0.0 && std::abs(out[i]) >= spec_.full_scale) {
      out[i] = std::copysign(spec_.full_scale, out[i]);
      if (saturated) *saturated = true;
    }
    if (spec_.lsb > 0.0) {
      const double counts = std::clamp(std::round(out[i] / spec_.lsb), -32768.0, 32767.0);
      out[i] = counts * spec_.lsb;
    }
  }
  return out;
}

}  // namespace flexnav
