#pragma once
// A moving instrument: the pose of its local frame (x = tangent pointing distally) at any arc
// and time. The simulator differentiates these poses to get IMU signals.
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

class InstrumentMotion {
 public:
  virtual ~InstrumentMotion() = default;
  /// Frames at each arc (mm from arc 0) at time t (s); times outside [0, duration] clamp.
  virtual std::vector<Pose> segmentFrames(double t_s, const std::vector<double>& arcs_mm) const = 0;
  virtual double duration_s() const = 0;
  /// True while the whole instrument is at rest.
  virtual bool isStill(double t_s) const = 0;
};

}  // namespace flexnav
