#pragma once
// Slow rotations that no filter constant was chosen on (the slow-rotation suite is the tuning
// set): steady turns at 2, 3.5 and 5 deg/s about axes tilted 20, 45 and 70 deg from the vertical
// at a random azimuth, each without a still start and after 2 s still (too short for a rest);
// rolls of +-34 deg about the vertical and a tilted axis; turns of 30 deg with pauses between.
// Every case starts from its own random orientation; ICM-20948 noise and 0.3 deg/s bias per axis.
#include <random>
#include <string>
#include <vector>

#include "core/sim/motion_profile.h"
#include "tests/core/orientation/slow_rotation_suite.h"

namespace flexnav::testing {

struct HeldOutCase {
  SensorRotationCase rotation;
  Eigen::Quaterniond start;
  bool steady_turn = false;  // a steady turn at 2-5 deg/s
};

namespace held_out {

inline Eigen::Vector3d tiltedAxis(double tilt_deg, double azimuth_rad) {
  const double tilt = tilt_deg * kDegToRad;
  return Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth_rad), std::sin(tilt) * std::sin(azimuth_rad), std::cos(tilt));
}

inline SensorRotationCase motion(const std::string& name, const Eigen::Vector3d& axis, double still_s, double seconds,
                                 std::function<double(double)> angle_deg) {
  return {name, axis.normalized(), [still_s, angle_deg](double t) { return t <= still_s ? 0.0 : angle_deg(t - still_s); },
          still_s + seconds};
}

// 30 deg in 10 s (minimum jerk: 3 deg/s on average), 6 s still, and back, repeated.
inline double turnsWithPauses(double t_s) {
  const double cycle = std::fmod(t_s, 32.0);
  const double out = cycle < 10.0 ? minimumJerk(cycle / 10.0) : cycle < 16.0 ? 1.0 : cycle < 26.0 ? 1.0 - minimumJerk((cycle - 16.0) / 10.0) : 0.0;
  return 30.0 * out;
}

}  // namespace held_out

inline std::vector<HeldOutCase> heldOutRotationCases() {
  using held_out::motion;
  using held_out::tiltedAxis;
  std::mt19937_64 rng(20311);
  std::uniform_real_distribution<double> azimuth(-kPi, kPi);
  auto randomStart = [&rng] {
    std::normal_distribution<double> n;
    return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
  };
  std::vector<HeldOutCase> cases;
  for (double still_s : {0.0, 2.0})
    for (double tilt_deg : {20.0, 45.0, 70.0})
      for (double rate_dps : {2.0, 3.5, 5.0}) {
        const std::string name = "tilt " + std::to_string(static_cast<int>(tilt_deg)) + " steady " +
                                 std::to_string(rate_dps).substr(0, 3) + " deg/s, " +
                                 std::to_string(static_cast<int>(still_s)) + " s still";
        cases.push_back({motion(name, tiltedAxis(tilt_deg, azimuth(rng)), still_s, 60.0, [rate_dps](double t) { return rate_dps * t; }),
                         randomStart(), true});
      }
  cases.push_back({motion("vertical roll +-34 deg / 29 s, no still", Eigen::Vector3d::UnitZ(), 0.0, 87.0,
                          [](double t) { return 34.0 * std::sin(2.0 * kPi * t / 29.0); }),
                   randomStart()});
  cases.push_back({motion("tilt 45 roll +-34 deg / 23 s, 2 s still", tiltedAxis(45.0, azimuth(rng)), 2.0, 69.0,
                          [](double t) { return 34.0 * std::sin(2.0 * kPi * t / 23.0); }),
                   randomStart()});
  cases.push_back({motion("tilt 60 30 deg turns with pauses, no still", tiltedAxis(60.0, azimuth(rng)), 0.0, 96.0,
                          held_out::turnsWithPauses),
                   randomStart()});
  cases.push_back({motion("vertical 30 deg turns with pauses, 2 s still", Eigen::Vector3d::UnitZ(), 2.0, 96.0,
                          held_out::turnsWithPauses),
                   randomStart()});
  cases.push_back({motion("horizontal 30 deg turns with pauses, no still", tiltedAxis(90.0, azimuth(rng)), 0.0, 96.0,
                          held_out::turnsWithPauses),
                   randomStart()});
  return cases;
}

/// The held-out cases' errors from 3 s on, with the ICM-20948's noise and 0.3 deg/s bias per axis.
inline std::vector<RotationCaseError> runHeldOutRotation(const AhrsSettings& settings = {}) {
  std::vector<RotationCaseError> errors;
  std::uint64_t seed = 7001;
  for (const HeldOutCase& c : heldOutRotationCases())
    errors.push_back(runRotationCase(c.rotation, c.start, datasheetNoiseAndBias(), seed++, settings, 3.0));
  return errors;
}

}  // namespace flexnav::testing
