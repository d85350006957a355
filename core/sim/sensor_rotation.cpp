#include "core/sim/sensor_rotation.h"

#include <cmath>

#include "core/common/units.h"
#include "core/sim/mems_error_model.h"
#include "core/sim/motion_profile.h"

namespace flexnav {

namespace {

Eigen::Quaterniond orientationAt(const SensorRotationCase& c, const Eigen::Quaterniond& start, double t_s) {
  return (Eigen::Quaterniond(Eigen::AngleAxisd(c.angle_deg(t_s) * kDegToRad, c.axis_world)) * start).normalized();
}

// Only noise and quantisation: a calibrated sensor's offsets, scales and cross-axis terms are gone.
MemsSpec noiseOnly() {
  MemsSpec spec = MemsSpec::icm20948();
  for (TriadErrorSpec* t : {&spec.accel, &spec.gyro, &spec.mag}) {
    t->bias_bound = t->scale_bound = t->cross_axis_bound = 0.0;
    t->bias_random_walk = 0.0;
  }
  return spec;
}

SensorRotationCase rotationCase(const std::string& name, const Eigen::Vector3d& axis, double still_s, double seconds,
                                std::function<double(double)> motion_deg) {
  return {name, axis.normalized(), [still_s, motion_deg](double t) { return t <= still_s ? 0.0 : motion_deg(t - still_s); },
          still_s + seconds};
}

}  // namespace

SensorRecording simulateSensorMotion(const std::function<Eigen::Quaterniond(double t_s)>& orientation, double duration_s,
                                     double rate_hz, const SensorNoise& noise, std::uint64_t seed, const EarthModel& earth) {
  std::mt19937_64 rng(seed);
  const MemsSpec spec = noise.datasheet_noise ? noiseOnly() : MemsSpec::ideal();
  TriadErrors accel(spec.accel, rng), gyro(spec.gyro, rng), mag(spec.mag, rng);
  SensorRecording r;
  const double period_s = 1.0 / rate_hz;
  const int n = static_cast<int>(std::floor(duration_s * rate_hz)) + 1;
  bool saturated = false;
  for (int k = 0; k < n; ++k) {
    const double t = k * period_s;
    const Eigen::Quaterniond q = orientation(t);
    // The mean rate over the period before the sample (a MEMS gyro's output is low-passed so).
    const Eigen::Quaterniond before = orientation(t - period_s);
    const Eigen::AngleAxisd turn(before.conjugate() * q);  // in the sensor frame
    ImuSample s;
    s.t_s = t;
    s.gyro_radps = gyro.measure(turn.axis() * turn.angle() / period_s, rate_hz, rng, &saturated) + noise.gyro_bias_radps;
    s.accel_mps2 = accel.measure(q.conjugate() * -earth.gravityWorld_mps2(), rate_hz, rng, &saturated);
    s.mag_uT = mag.measure(q.conjugate() * earth.fieldWorld_uT(), rate_hz, rng, &saturated);
    r.samples.push_back(s);
    r.truth.push_back(q);
  }
  return r;
}

SensorRecording simulateSensorRotation(const SensorRotationCase& c, const Eigen::Quaterniond& start, double rate_hz,
                                       const SensorNoise& noise, std::uint64_t seed, const EarthModel& earth) {
  return simulateSensorMotion([&](double t) { return orientationAt(c, start, t); }, c.duration_s, rate_hz, noise, seed, earth);
}

std::vector<SensorRotationCase> slowRotationSuite(double still_s) {
  const std::vector<std::pair<std::string, Eigen::Vector3d>> axes = {
      {"horizontal", Eigen::Vector3d::UnitX()}, {"tilted", Eigen::Vector3d(1.0, 0.0, 1.0)}, {"vertical", Eigen::Vector3d::UnitZ()}};
  std::vector<SensorRotationCase> suite;
  for (const auto& [axis_name, axis] : axes) {
    for (double rate_dps : {0.5, 2.0, 5.0})
      suite.push_back(rotationCase(axis_name + " steady " + std::to_string(rate_dps).substr(0, 3) + " deg/s", axis, still_s,
                                   60.0, [rate_dps](double t) { return rate_dps * t; }));
    suite.push_back(rotationCase(axis_name + " roll +-34 deg / 37 s", axis, still_s, 74.0,
                                 [](double t) { return 34.0 * std::sin(2.0 * kPi * t / 37.0); }));
    suite.push_back(rotationCase(axis_name + " 10 deg turn in 5 s, then still", axis, still_s, 65.0,
                                 [](double t) { return 10.0 * minimumJerk(t / 5.0); }));
  }
  return suite;
}

}  // namespace flexnav
