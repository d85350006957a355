#include "core/sim/raw_chain_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace flexnav {

RawChainGenerator::RawChainGenerator(int sensors, double rate_hz, const MemsSpec& spec,
                                     const EarthModel& earth, std::uint64_t seed)
    : rate_hz_(rate_hz), spec_(spec), earth_(earth), rng_(seed) {
  if (spec.accel.lsb <= 0.0 || spec.gyro.lsb <= 0.0 || spec.mag.lsb <= 0.0)
    throw std::invalid_argument("raw counts need a quantising sensor model (lsb > 0)");
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < sensors; ++i) {
    Eigen::Vector3d axis(unit(rng_), unit(rng_), unit(rng_));
    if (axis.norm() < 1e-3) axis = Eigen::Vector3d::UnitX();
    const double amplitude = (2.0 + 3.0 * std::abs(unit(rng_))) * kDegToRad;
    const double frequency = 0.1 + 0.4 * std::abs(unit(rng_));
    const double phase = kPi * unit(rng_);
    TriadErrors accel(spec.accel, rng_), gyro(spec.gyro, rng_), mag(spec.mag, rng_);
    sensors_.push_back({axis.normalized(), amplitude, frequency, phase, accel, gyro, mag});
  }
}

std::vector<RawCounts> RawChainGenerator::sample(std::uint64_t index) {
  const double t = static_cast<double>(index) / rate_hz_;
  std::vector<RawCounts> out;
  out.reserve(sensors_.size());
  for (auto& s : sensors_) {
    const double w = 2.0 * kPi * s.frequency_hz;
    const double angle = s.amplitude_rad * std::sin(w * t + s.phase_rad);
    const double rate = s.amplitude_rad * w * std::cos(w * t + s.phase_rad);
    // Sensor to world is a rotation about a fixed axis, so the body rate lies along that axis.
    const Eigen::Matrix3d world_to_sensor = Eigen::AngleAxisd(angle, s.axis).toRotationMatrix().transpose();
    const Eigen::Vector3d specific_force = -(world_to_sensor * earth_.gravityWorld_mps2());
    const Eigen::Vector3d field = world_to_sensor * earth_.fieldWorld_uT();
    const Eigen::Vector3d accel = s.accel.measure(specific_force, rate_hz_, rng_, nullptr);
    const Eigen::Vector3d gyro = s.gyro.measure(rate * s.axis, rate_hz_, rng_, nullptr);
    const Eigen::Vector3d mag = s.mag.measure(field, rate_hz_, rng_, nullptr);
    RawCounts c{};
    for (int k = 0; k < 3; ++k) {
      c[k] = countOf(accel[k], spec_.accel.lsb);
      c[3 + k] = countOf(gyro[k], spec_.gyro.lsb);
      c[6 + k] = countOf(mag[k], spec_.mag.lsb);
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace flexnav
