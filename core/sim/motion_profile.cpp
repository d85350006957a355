#include "core/sim/motion_profile.h"

#include <algorithm>

namespace flexnav {

double minimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

MotionProfile& MotionProfile::hold(double seconds) { return move(0.0, seconds); }

MotionProfile& MotionProfile::move(double delta, double seconds) {
  const double t0 = duration_s();
  const double v0 = endValue();
  segments_.push_back({t0, t0 + seconds, v0, v0 + delta});
  return *this;
}

double MotionProfile::valueAt(double t_s) const {
  if (segments_.empty() || t_s <= 0.0) return start_value_;
  auto it = std::lower_bound(segments_.begin(), segments_.end(), t_s,
                             [](const Segment& s, double t) { return s.t1 < t; });
  if (it == segments_.end()) return endValue();
  return it->v0 + (it->v1 - it->v0) * minimumJerk((t_s - it->t0) / (it->t1 - it->t0));
}

bool MotionProfile::isStill(double t_s) const {
  for (const auto& s : segments_)
    if (t_s >= s.t0 && t_s <= s.t1) return s.v0 == s.v1;
  return true;
}

}  // namespace flexnav
