#include "core/sim/calibration_tumble.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/common/units.h"
#include "core/sim/motion_profile.h"

namespace flexnav {

namespace {
constexpr double kStillStart_s = 3.0;
constexpr double kTurn_s = 1.5;
constexpr double kHold_s = 2.0;

// Point k of n spread evenly over the unit sphere (the golden-angle spiral).
Eigen::Vector3d fibonacciDirection(int k, int n) {
  const double z = 1.0 - (2.0 * k + 1.0) / n;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = k * kPi * (3.0 - std::sqrt(5.0));
  return {r * std::cos(phi), r * std::sin(phi), z};
}
}  // namespace

CalibrationTumbleMotion::CalibrationTumbleMotion(const Eigen::Vector3d& centre_mm, double length_mm,
                                                 double duration_s, std::uint64_t seed)
    : centre_mm_(centre_mm), length_mm_(length_mm), duration_s_(duration_s) {
  const int turns = static_cast<int>(std::floor((duration_s - kStillStart_s - kHold_s) / (kTurn_s + kHold_s)));
  if (turns < 9) throw std::invalid_argument("a calibration recording needs at least 10 orientations (38 s)");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> heading(0.0, 2.0 * kPi);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  keyframes_.push_back(Eigen::Quaterniond::Identity());  // lying flat: the start pose
  for (int k = 0; k < turns; ++k) {
    // Up, seen from the instrument, is direction k; the heading about up is random.
    const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(fibonacciDirection(k, turns), up);
    keyframes_.push_back((Eigen::Quaterniond(Eigen::AngleAxisd(heading(rng), up)) * tilt).normalized());
  }
}

Eigen::Quaterniond CalibrationTumbleMotion::orientationAt(double t_s) const {
  const double since_start = t_s - kStillStart_s;
  if (since_start <= 0.0) return keyframes_.front();
  const int k = static_cast<int>(since_start / (kTurn_s + kHold_s));
  if (k + 1 >= static_cast<int>(keyframes_.size())) return keyframes_.back();
  const double in_cycle = since_start - k * (kTurn_s + kHold_s);
  return keyframes_[k].slerp(minimumJerk(in_cycle / kTurn_s), keyframes_[k + 1]);
}

bool CalibrationTumbleMotion::isStill(double t_s) const {
  const double since_start = t_s - kStillStart_s;
  return since_start <= 0.0 || std::fmod(since_start, kTurn_s + kHold_s) >= kTurn_s;
}

std::vector<Pose> CalibrationTumbleMotion::segmentFrames(double t_s, const std::vector<double>& arcs_mm) const {
  const Eigen::Quaterniond q = orientationAt(t_s);
  std::vector<Pose> frames;
  frames.reserve(arcs_mm.size());
  for (double arc : arcs_mm) frames.push_back({centre_mm_ + q * Eigen::Vector3d(arc - 0.5 * length_mm_, 0, 0), q});
  return frames;
}

}  // namespace flexnav
