#pragma once
// The tracked base as it arrives from an external tracker (io/igtl/igtl_pose_receiver.h), read at
// a frame's arrival time: interpolated between the poses around it, the newest held when the
// frame is newer (the tracker's latency), none before the first. Thread-safe; keeps the last 10 s.
// A stamp before the newest replaces the poses stamped at or after it: the tracker's clock was
// set back, or they were stamped ahead; either way the newest pose is where the base is.
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>

#include "core/common/samples.h"

namespace flexnav {

class LiveBaseTrack {
 public:
  /// A pose at `unix_us`, in place of any stamped at or after it.
  void add(std::uint64_t unix_us, const Pose& pose);
  std::optional<Pose> at(std::uint64_t unix_us) const;
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::deque<std::pair<std::uint64_t, Pose>> poses_;
};

}  // namespace flexnav
