#pragma once
// An OpenIGTLink client that receives one tool's pose from a tracker's server (PlusServer fed by
// an optical tracker, `BaseToTracker`): connects to HOST:PORT, reconnects with back-off (0.1 s
// doubling to 2 s, never a tight loop), and hands every TRANSFORM of that name to a callback on
// its own thread, its matrix as sent: whether it is a pose to use is judged by the caller
// (io/live/tracker_pose_gate.h). Other messages are passed over.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <Eigen/Core>

namespace flexnav {

struct IgtlAddress {
  std::string host;
  int port = 0;
  std::string name;  // the TRANSFORM's device name
};

/// "HOST:PORT:NAME"; throws std::invalid_argument with what is wrong.
IgtlAddress parseIgtlAddress(const std::string& text);

/// One TRANSFORM of the tool, unchecked.
struct TrackerTransform {
  std::uint64_t stamp_unix_us = 0;     // the sender's stamp; its arrival when the sender stamps none
  std::uint64_t received_unix_us = 0;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // mm
};

struct IgtlPoseReceiverCounts {
  std::uint64_t poses = 0;  // TRANSFORMs of the tool received, before any check of their values
  std::uint64_t connects = 0;
  bool connected = false;
};

class IgtlPoseReceiver {
 public:
  IgtlPoseReceiver(IgtlAddress address, std::function<void(const TrackerTransform&)> on_pose);
  ~IgtlPoseReceiver();  // stops within 0.1 s
  IgtlPoseReceiver(const IgtlPoseReceiver&) = delete;
  IgtlPoseReceiver& operator=(const IgtlPoseReceiver&) = delete;

  IgtlPoseReceiverCounts counts() const;
  const IgtlAddress& address() const { return address_; }

 private:
  void run();
  int connectOnce() const;
  void receive(int fd);
  bool handle(const std::uint8_t* message, std::size_t size);

  IgtlAddress address_;
  std::function<void(const TrackerTransform&)> on_pose_;
  mutable std::mutex mutex_;
  IgtlPoseReceiverCounts counts_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace flexnav
