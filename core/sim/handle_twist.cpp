#include "core/sim/handle_twist.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/common/units.h"

namespace flexnav {

namespace {

constexpr double kMinimumJerkPeak = 1.875;  // peak rate of a minimum-jerk move: 1.875 delta / T

// The next move from `angle`: a slow drift or a turn, its sign chosen to stay within the bound.
std::pair<double, double> nextMove(double angle, std::mt19937_64& rng, const TwistSettings& s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool turn = unit(rng) < 0.4;
  const double size = turn ? 20.0 + unit(rng) * (s.turn_max_deg - 20.0) : 5.0 + unit(rng) * 25.0;
  const double rate = turn ? 10.0 + unit(rng) * (s.turn_max_dps - 10.0)
                           : s.drift_min_dps + unit(rng) * (s.drift_max_dps - s.drift_min_dps);
  double delta = unit(rng) < 0.5 ? -size : size;
  if (std::abs(angle + delta) > s.bound_deg) delta = -delta;
  delta = std::clamp(angle + delta, -s.bound_deg, s.bound_deg) - angle;
  // Both are minimum-jerk moves that peak at their rate (a drift spends much of its time slower).
  const double seconds = kMinimumJerkPeak * std::abs(delta) / rate;
  return {delta, std::max(seconds, 0.5)};
}

}  // namespace

MotionProfile handleTwistProfile(double duration_s, std::uint64_t seed, const TwistSettings& settings) {
  std::mt19937_64 rng(seed * 7919 + 13);
  std::uniform_real_distribution<double> hold_s(0.5, 4.0);
  MotionProfile twist(0.0);
  twist.hold(settings.start_s);
  const double end_s = duration_s - settings.end_still_s;
  while (twist.duration_s() < end_s) {
    const auto [delta, seconds] = nextMove(twist.endValue(), rng, settings);
    if (twist.duration_s() + seconds > end_s) break;
    twist.move(delta, seconds).hold(std::min(hold_s(rng), end_s - twist.duration_s()));
  }
  twist.hold(std::max(0.0, duration_s - twist.duration_s()));
  return twist;
}

TwistedMotion::TwistedMotion(std::unique_ptr<InstrumentMotion> motion, MotionProfile twist_deg)
    : motion_(std::move(motion)), twist_deg_(std::move(twist_deg)) {}

std::vector<Pose> TwistedMotion::segmentFrames(double t_s, const std::vector<double>& arcs_mm) const {
  std::vector<Pose> frames = motion_->segmentFrames(t_s, arcs_mm);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(twist_deg_.valueAt(t_s) * kDegToRad, Eigen::Vector3d::UnitX()));
  for (Pose& f : frames) f.orientation = (f.orientation * turn).normalized();
  return frames;
}

}  // namespace flexnav
