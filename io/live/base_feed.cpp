#include "io/live/base_feed.h"

namespace flexnav {

namespace {

constexpr std::size_t kMaxUnrecorded = 100000;  // a caller that never takes them: no unbounded growth

}  // namespace

BaseFeed::BaseFeed(const std::string& address) : address_(address) {
  receiver_ = std::make_unique<IgtlPoseReceiver>(parseIgtlAddress(address), [this](const TrackedPose& pose) {
    track_.add(pose.unix_us, pose.pose);
    std::lock_guard<std::mutex> lock(mutex_);
    if (new_.size() < kMaxUnrecorded) new_.push_back(pose);
  });
}

std::vector<TrackedPose> BaseFeed::takeNew() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TrackedPose> taken;
  taken.swap(new_);
  return taken;
}

}  // namespace flexnav
