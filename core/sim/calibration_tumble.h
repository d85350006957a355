#pragma once
// The calibration recording: the straight chain in a fixture, turned about its middle through
// orientations spread evenly over the sphere (each sensor sees gravity and the Earth field from
// every side), holding still in each, as the paper's calibration asks (section 2).
#include <cstdint>
#include <vector>

#include "core/sim/instrument_motion.h"

namespace flexnav {

class CalibrationTumbleMotion : public InstrumentMotion {
 public:
  /// As many orientations as fit in `duration_s` (a 3 s still start, then 1.5 s turns and
  /// 2 s holds); the gravity directions in the instrument frame lie on a Fibonacci sphere.
  CalibrationTumbleMotion(const Eigen::Vector3d& centre_mm, double length_mm, double duration_s,
                          std::uint64_t seed);

  std::vector<Pose> segmentFrames(double t_s, const std::vector<double>& arcs_mm) const override;
  double duration_s() const override { return duration_s_; }
  bool isStill(double t_s) const override;
  int orientations() const { return static_cast<int>(keyframes_.size()); }

 private:
  Eigen::Quaterniond orientationAt(double t_s) const;

  Eigen::Vector3d centre_mm_;
  double length_mm_;
  double duration_s_;
  std::vector<Eigen::Quaterniond> keyframes_;  // instrument frame to world, one per hold
};

}  // namespace flexnav
