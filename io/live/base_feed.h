#pragma once
// The tracked base from an external tracker, for the live pipeline and the recorder: receives the
// tool's pose over OpenIGTLink (io/igtl/igtl_pose_receiver.h), lets through only the poses that
// are poses (io/live/tracker_pose_gate.h), answers "where was the base when this frame arrived"
// (io/live/live_base_track.h) and keeps the poses not yet recorded.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "io/igtl/igtl_pose_receiver.h"
#include "io/live/live_base_track.h"
#include "io/live/tracker_pose_gate.h"

namespace flexnav {

struct BaseFeedCounts {
  std::uint64_t received = 0;     // TRANSFORMs of the tool, before their values were judged
  std::uint64_t poses = 0;        // admitted: used and recorded
  TrackerPoseRefusals refused;
  std::uint64_t stamps_back = 0;  // admitted poses stamped before the one before them
  std::uint64_t connects = 0;
  bool connected = false;
  IgtlDropCounts drops;           // the tracker server's bad messages (io/igtl/igtl_message_reader.h)
};

class BaseFeed {
 public:
  /// `address`: HOST:PORT:NAME; a malformed one throws std::invalid_argument. Connects in the
  /// background and keeps trying: a tracker started later is picked up.
  explicit BaseFeed(const std::string& address);

  /// The base's pose at `unix_us`; none before the first pose arrived.
  std::optional<Pose> at(std::uint64_t unix_us) const { return track_.at(unix_us); }
  /// The poses that arrived since the last call, for a recording.
  std::vector<TrackedPose> takeNew();
  BaseFeedCounts counts() const;
  const std::string& address() const { return address_; }

 private:
  std::string address_;
  LiveBaseTrack track_;
  mutable std::mutex mutex_;
  TrackerPoseGate gate_;
  std::vector<TrackedPose> new_;
  std::unique_ptr<IgtlPoseReceiver> receiver_;  // last: its thread uses the members above
};

}  // namespace flexnav
