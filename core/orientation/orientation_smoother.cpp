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
  // After a clip a run's error is unbounded; its second-order low-pass forgets 95 % of it in 3 tau.
  const double recovery_s = 3.0 * settings.tau_acc_s;
  const std::vector<double> forward_s = forwardRunSettling_s(samples, recovery_s);
  const std::vector<double> backward_s = backwardRunSettling_s(samples, recovery_s);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Quaterniond b = turnedOn(backward[n - 1 - i], samples[i].gyro_radps, settings.gyro_delay_s);
    // The settling of the accelerometer's low-pass, whose lag the blend cancels.
    const double share = backwardShare(forward_s[i], backward_s[i], settings.tau_acc_s);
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

double backwardShare(double forward_s, double backward_s, double settle_s) {
  const double forward = 1.0 - std::exp(-std::max(0.0, forward_s) / settle_s);
  const double backward = 1.0 - std::exp(-std::max(0.0, backward_s) / settle_s);
  if (!(forward + backward > 0.0)) return 0.0;  // neither has run clean: the forward run, as live
  return backward / (forward + backward);
}

std::vector<double> forwardRunSettling_s(const std::vector<ImuSample>& samples, double clip_recovery_s) {
  std::vector<double> since(samples.size());
  double from_s = samples.empty() ? 0.0 : samples.front().t_s;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].clipped) from_s = samples[i].t_s + clip_recovery_s;
    since[i] = std::max(0.0, samples[i].t_s - from_s);
  }
  return since;
}

std::vector<double> backwardRunSettling_s(const std::vector<ImuSample>& samples, double clip_recovery_s) {
  std::vector<double> until(samples.size());
  double to_s = samples.empty() ? 0.0 : samples.back().t_s;
  for (size_t i = samples.size(); i-- > 0;) {
    if (samples[i].clipped) to_s = samples[i].t_s - clip_recovery_s;
    until[i] = std::max(0.0, to_s - samples[i].t_s);
  }
  return until;
}

std::vector<Eigen::Quaterniond> smoothedOrientations(const std::vector<ImuSample>& samples, const AhrsSettings& settings,
                                                     FieldAccount* field) {
  BothRuns runs = runBothWays(samples, settings, field);
  for (size_t i = 0; i < samples.size(); ++i) runs.forward[i] = withInclination(runs.forward[i], runs.ups[i]);
  return runs.forward;
}

}  // namespace flexnav
