#pragma once
// Scalar motion profiles over time: holds and minimum-jerk moves (Flash & Hogan 1985), C2 in
// time so the simulated accelerometer sees no steps.
#include <vector>

namespace flexnav {

/// The minimum-jerk blend 10 t^3 - 15 t^4 + 6 t^5 of tau in [0, 1] (clamped): zero velocity
/// and acceleration at both ends.
double minimumJerk(double tau);

class MotionProfile {
 public:
  explicit MotionProfile(double start_value = 0.0) : start_value_(start_value) {}
  /// Stay at the current value for `seconds`.
  MotionProfile& hold(double seconds);
  /// Move by `delta` over `seconds` with a minimum-jerk velocity profile.
  MotionProfile& move(double delta, double seconds);

  double valueAt(double t_s) const;
  double duration_s() const { return segments_.empty() ? 0.0 : segments_.back().t1; }
  double endValue() const { return segments_.empty() ? start_value_ : segments_.back().v1; }
  /// True where the value is constant (a still period) at time t.
  bool isStill(double t_s) const;

 private:
  struct Segment { double t0, t1, v0, v1; };
  double start_value_;
  std::vector<Segment> segments_;
};

}  // namespace flexnav
