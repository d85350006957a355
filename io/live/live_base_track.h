#pragma once
// The tracked base as it arrives from an external tracker (io/igtl/igtl_pose_receiver.h), read at
// a frame's arrival time: interpolated between the poses around it, the newest held when the
// frame is newer (the tracker's latency), none before the first. Thread-safe; keeps the last 10 s.
// A stamp before the newest starts the track afresh: the tracker's clock was set back, or the
// poses before were stamped ahead; either way the newest pose is where the base is.
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>

#include "core/common/samples.h"

namespace flexnav {

class LiveBaseTrack {
 public:
  /// A pose at `unix_us`; one not newer than the newest replaces the track.
  void add(std::uint64_t unix_us, const Pose& pose);
  std::optional<Pose> at(std::uint64_t unix_us) const;
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::deque<std::pair<std::uint64_t, Pose>> poses_;
};

}  // namespace flexnav
