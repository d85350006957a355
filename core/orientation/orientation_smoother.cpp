#include "core/orientation/orientation_smoother.h"

#include <algorithm>
#include <cmath>

namespace flexnav {

namespace {

// The series backwards: sample j is sample n-1-j at the time before the end, and the rate over the
// step to it is the one the forward run used over the same interval (held at its end), negated.
std::vector<ImuSample> reversedInTime(const std::vector<ImuSample>& samples) {
  const size_t n = samples.size();
  std::vector<ImuSample> reversed(n);
  for (size_t j = 0; j < n; ++j) {
    const size_t i = n - 1 - j;
    reversed[j] = samples[i];
    reversed[j].t_s = samples.back().t_s - samples[i].t_s;
    reversed[j].gyro_radps = -samples[std::min(n - 1, i + 1)].gyro_radps;
  }
  return reversed;
}

// The forward run turns its output on by the rate over the gyro's delay; backwards the delay would
// be an advance, so the backward run has none and its output is turned on here, forward in time.
Eigen::Quaterniond turnedOn(const Eigen::Quaterniond& q, const Eigen::Vector3d& rate, double delay_s) {
  const double angle = rate.norm() * delay_s;
  if (!(angle > 0.0)) return q;
  return (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate / rate.norm()))).normalized();
}

Eigen::Vector3d upInSensor(const Eigen::Quaterniond& q) { return q.conjugate() * Eigen::Vector3d::UnitZ(); }

struct BothRuns {
  std::vector<Eigen::Quaterniond> forward;
  std::vector<Eigen::Vector3d> ups;
};

BothRuns runBothWays(const std::vector<ImuSample>& samples, const AhrsSettings& settings, FieldAccount* field) {
  Ahrs forward(settings);
  BothRuns runs{ahrsOrientations(forward, samples, field), {}};
  for (const Eigen::Quaterniond& q : runs.forward) runs.ups.push_back(upInSensor(q));
  if (samples.size() < 2) return runs;
  AhrsSettings backward_settings = settings;
  backward_settings.gyro_delay_s = 0.0;
  // The backward run begins where the forward one ended, its orientation and its bias known as well
  // as that run knew them (the rates are negated, so is the bias): else, where a recording was cut
  // in motion, it would start levelled on an accelerometer that reads motion too, with no bias.
  Ahrs backward_ahrs(backward_settings);
  backward_ahrs.startFrom(runs.forward.back(), -forward.gyroBias(), forward.gyroBiasCovariance());
  const std::vector<Eigen::Quaterniond> backward = ahrsOrientations(backward_ahrs, reversedInTime(samples));
  const size_t n = samples.size();
  const double begin_s = samples.front().t_s, end_s = samples.back().t_s;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Quaterniond b = turnedOn(backward[n - 1 - i], samples[i].gyro_radps, settings.gyro_delay_s);
    // The settling of the accelerometer's low-pass, whose lag the blend cancels.
    const double share = backwardShare(samples[i].t_s, begin_s, end_s, settings.tau_acc_s);
    runs.ups[i] = upInSensor(runs.forward[i].slerp(share, b));
  }
  return runs;
}

}  // namespace

Eigen::Quaterniond withInclination(const Eigen::Quaterniond& q, const Eigen::Vector3d& up) {
  return (q * Eigen::Quaterniond::FromTwoVectors(up, upInSensor(q))).normalized();
}

std::vector<Eigen::Vector3d> smoothedUps(const std::vector<ImuSample>& samples, const AhrsSettings& settings) {
  return runBothWays(samples, settings, nullptr).ups;
}

double backwardShare(double t_s, double begin_s, double end_s, double settle_s) {
  const double forward = 1.0 - std::exp(-std::max(0.0, t_s - begin_s) / settle_s);
  const double backward = 1.0 - std::exp(-std::max(0.0, end_s - t_s) / settle_s);
  if (!(forward + backward > 0.0)) return 0.5;
  return backward / (forward + backward);
}

std::vector<Eigen::Quaterniond> smoothedOrientations(const std::vector<ImuSample>& samples, const AhrsSettings& settings,
                                                     FieldAccount* field) {
  BothRuns runs = runBothWays(samples, settings, field);
  for (size_t i = 0; i < samples.size(); ++i) runs.forward[i] = withInclination(runs.forward[i], runs.ups[i]);
  return runs.forward;
}

}  // namespace flexnav
