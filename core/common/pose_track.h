#pragma once
// A pose over time (the tracked base of the instrument), read at any time by linear
// interpolation of position and slerp of orientation; held constant outside its span.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

/// A pose from an external tracker: its time stamp and its arrival, both Unix time in us.
struct TrackedPose {
  std::uint64_t unix_us = 0;           // the sender's stamp; its arrival when the sender stamps none
  std::uint64_t received_unix_us = 0;
  Pose pose;                           // mm
};

/// The pose a fraction `f` (0..1) of the way from `a` to `b`: positions linear, orientations slerped.
Pose interpolatePose(const Pose& a, const Pose& b, double f);

class PoseTrack {
 public:
  PoseTrack() = default;
  /// Throws std::invalid_argument when the times do not increase.
  explicit PoseTrack(std::vector<std::pair<double, Pose>> poses);

  bool empty() const { return poses_.empty(); }
  double firstTime_s() const { return poses_.front().first; }
  double lastTime_s() const { return poses_.back().first; }
  Pose at(double t_s) const;

 private:
  std::vector<std::pair<double, Pose>> poses_;
};

/// Tracked poses as a track over their stamps (Unix s); a stamp not after the last replaces the
/// poses stamped at or after it (they were stamped ahead, or the tracker's clock went back), as
/// the live track does (io/live/live_base_track.h).
/// Empty for no poses.
PoseTrack trackOfStamps(const std::vector<TrackedPose>& poses);

}  // namespace flexnav
