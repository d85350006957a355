#pragma once
// An OpenIGTLink client that receives one tool's pose from a tracker's server (PlusServer fed by
// an optical tracker, `BaseToTracker`): connects to HOST:PORT, reconnects with back-off (0.1 s
// doubling to 2 s, never a tight loop), and hands every TRANSFORM of that name to a callback on
// its own thread, its matrix as sent: whether it is a pose to use is judged by the caller
// (io/live/tracker_pose_gate.h). Other messages are passed over. Every message is checked before
// its body is read (io/igtl/igtl_message_reader.h): a malformed one drops the connection with one
// log line naming the server and why; one with a bad CRC is dropped alone. Both are counted.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <Eigen/Core>

#include "io/igtl/igtl_message_reader.h"
#include "io/igtl/igtl_peer.h"

namespace flexnav {

struct IgtlAddress {
  std::string host;
  int port = 0;
  std::string name;  // the TRANSFORM's device name
};

/// "HOST:PORT:NAME"; throws std::invalid_argument with what is wrong.
IgtlAddress parseIgtlAddress(const std::string& text);

/// How the receiver reads a tracker's server: TRANSFORMs named `name` kept, all else passed over
/// unread (an image stream on the same server, up to 64 MiB a message).
IgtlReadRules poseReadRules(const std::string& name);

/// One TRANSFORM of the tool, unchecked.
struct TrackerTransform {
  std::uint64_t stamp_unix_us = 0;     // the sender's stamp; its arrival when the sender stamps none
  std::uint64_t received_unix_us = 0;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // mm
};

/// The matrix a kept TRANSFORM carries (its 48-byte content, as poseReadRules leaves it), stamped
/// with the header's time (`received_unix_us` when it has none); none for another content size.
std::optional<TrackerTransform> trackerTransformOf(const IgtlPeerMessage& transform, std::uint64_t received_unix_us);

struct IgtlPoseReceiverCounts {
  std::uint64_t poses = 0;  // TRANSFORMs of the tool received, before any check of their values
  std::uint64_t connects = 0;
  bool connected = false;
  IgtlDropCounts drops;  // the server's bad messages, summed over connections
};

class IgtlPoseReceiver {
 public:
  /// `log`: a line per connection made, ended or dropped (empty: stderr).
  IgtlPoseReceiver(IgtlAddress address, std::function<void(const TrackerTransform&)> on_pose, IgtlLog log = {});
  ~IgtlPoseReceiver();  // stops within 0.1 s
  IgtlPoseReceiver(const IgtlPoseReceiver&) = delete;
  IgtlPoseReceiver& operator=(const IgtlPoseReceiver&) = delete;

  IgtlPoseReceiverCounts counts() const;
  const IgtlAddress& address() const { return address_; }

 private:
  void run();
  int connectOnce() const;
  bool receive(int fd);
  void handle(const IgtlPeerMessage& transform);

  IgtlAddress address_;
  std::function<void(const TrackerTransform&)> on_pose_;
  IgtlLog log_;
  mutable std::mutex mutex_;
  IgtlPoseReceiverCounts counts_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace flexnav
