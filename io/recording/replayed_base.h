#pragma once
// The tracked base of a recording played back as a device (replay:FILE): a replayed frame arrives
// now, not when it was recorded, so its base is looked up by its device time stamp: the recorded
// frame with that stamp, its recorded arrival, the recorded base then (io/recording/recording.h).
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/common/pose_track.h"

namespace flexnav {

class ReplayedBase {
 public:
  /// The base of the recording at `device_address` when it is `replay:FILE[?speed=S]` and the
  /// recording holds one; none otherwise (a live device, a recording without a base).
  static std::optional<ReplayedBase> of(const std::string& device_address);

  /// The recorded base when the frame stamped `timestamp_us` (the decoder's unwrapped device
  /// clock) was recorded; none for a stamp the recording does not hold.
  std::optional<Pose> at(std::uint64_t timestamp_us) const;

 private:
  std::map<std::uint64_t, double> recorded_s_;  // device stamp -> recorded arrival, Unix s (first segment)
  PoseTrack base_;
};

}  // namespace flexnav
