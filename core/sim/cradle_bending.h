#pragma once
// A straight instrument lying in a cradle (base fixed) that bends in two planes and holds still
// between bends. Bishop curvature w(s, t) = a(t) sin(pi s / L) + b(t) sin(2 pi s / L) along
// n1 and n2, with the amplitudes moving by minimum-jerk steps between seeded random states.
#include <cstdint>

#include "core/sim/instrument_motion.h"
#include "core/sim/motion_profile.h"

namespace flexnav {

class CradleBendingMotion : public InstrumentMotion {
 public:
  /// `max_curvature_per_mm` bounds |w| (1/30 mm^-1 is what a colonoscope takes).
  CradleBendingMotion(const Pose& base, double length_mm, double duration_s,
                      double max_curvature_per_mm, std::uint64_t seed);

  std::vector<Pose> segmentFrames(double t_s, const std::vector<double>& arcs_mm) const override;
  double duration_s() const override { return amplitude_n1_.duration_s(); }
  bool isStill(double t_s) const override;

 private:
  Pose base_;
  double length_mm_;
  MotionProfile amplitude_n1_;  // 1/mm, along n1
  MotionProfile amplitude_n2_;  // 1/mm, along n2
};

}  // namespace flexnav
