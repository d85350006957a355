#pragma once
// The handle of a scope twisted as endoscopists do: the shaft is torsionally stiff, so every
// cross-section turns about its own tangent by the handle's angle (the centreline does not
// change). Slow drifts of a few deg/s, turns of tens of degrees at up to 30 deg/s, and holds, in
// a seeded sequence; the angle stays within a bound (a hand does not wind a scope up).
#include <cstdint>
#include <memory>

#include "core/sim/instrument_motion.h"
#include "core/sim/motion_profile.h"

namespace flexnav {

struct TwistSettings {
  double drift_min_dps = 0.5, drift_max_dps = 5.0;  // slow drifts: rate while drifting
  double turn_max_deg = 90.0;                       // a turn's size at most
  double turn_max_dps = 30.0;                       // a turn's peak rate at most
  double bound_deg = 90.0;                          // |angle| at most
  double start_s = 3.0;                             // no twist before (the still start)
  double end_still_s = 2.0;                         // nor in the last seconds
};

/// A seeded twist angle over time (deg), from start_s to duration_s - end_still_s.
MotionProfile handleTwistProfile(double duration_s, std::uint64_t seed, const TwistSettings& settings = {});

/// `motion` with every frame turned about its tangent (local x) by `twist_deg(t)`.
class TwistedMotion : public InstrumentMotion {
 public:
  TwistedMotion(std::unique_ptr<InstrumentMotion> motion, MotionProfile twist_deg);

  std::vector<Pose> segmentFrames(double t_s, const std::vector<double>& arcs_mm) const override;
  double duration_s() const override { return motion_->duration_s(); }
  bool isStill(double t_s) const override { return motion_->isStill(t_s) && twist_deg_.isStill(t_s); }
  const MotionProfile& twist() const { return twist_deg_; }

 private:
  std::unique_ptr<InstrumentMotion> motion_;
  MotionProfile twist_deg_;
};

}  // namespace flexnav
