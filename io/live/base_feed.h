#pragma once
// The tracked base from an external tracker, for the live pipeline and the recorder: receives the
// tool's pose over OpenIGTLink (io/igtl/igtl_pose_receiver.h), answers "where was the base when
// this frame arrived" (io/live/live_base_track.h) and keeps the poses not yet recorded.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "io/igtl/igtl_pose_receiver.h"
#include "io/live/live_base_track.h"

namespace flexnav {

class BaseFeed {
 public:
  /// `address`: HOST:PORT:NAME; a malformed one throws std::invalid_argument. Connects in the
  /// background and keeps trying: a tracker started later is picked up.
  explicit BaseFeed(const std::string& address);

  /// The base's pose at `unix_us`; none before the first pose arrived.
  std::optional<Pose> at(std::uint64_t unix_us) const { return track_.at(unix_us); }
  /// The poses that arrived since the last call, for a recording.
  std::vector<TrackedPose> takeNew();
  IgtlPoseReceiverCounts counts() const { return receiver_->counts(); }
  const std::string& address() const { return address_; }

 private:
  std::string address_;
  LiveBaseTrack track_;
  std::mutex mutex_;
  std::vector<TrackedPose> new_;
  std::unique_ptr<IgtlPoseReceiver> receiver_;  // last: its thread uses the members above
};

}  // namespace flexnav
