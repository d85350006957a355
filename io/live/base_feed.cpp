#include "io/live/base_feed.h"

namespace flexnav {

namespace {

constexpr std::size_t kMaxUnrecorded = 100000;  // a caller that never takes them: no unbounded growth

}  // namespace

BaseFeed::BaseFeed(const std::string& address) : address_(address) {
  receiver_ = std::make_unique<IgtlPoseReceiver>(parseIgtlAddress(address), [this](const TrackerTransform& transform) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<TrackedPose> pose = gate_.admit(transform);
    if (!pose) return;
    track_.add(pose->unix_us, pose->pose);
    if (new_.size() < kMaxUnrecorded) new_.push_back(*pose);
  });
}

BaseFeedCounts BaseFeed::counts() const {
  const IgtlPoseReceiverCounts received = receiver_->counts();
  std::lock_guard<std::mutex> lock(mutex_);
  BaseFeedCounts counts;
  counts.received = received.poses;
  counts.poses = gate_.admitted();
  counts.refused = gate_.refusals();
  counts.stamps_back = gate_.stampsBack();
  counts.connects = received.connects;
  counts.connected = received.connected;
  counts.drops = received.drops;
  return counts;
}

std::vector<TrackedPose> BaseFeed::takeNew() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TrackedPose> taken;
  taken.swap(new_);
  return taken;
}

}  // namespace flexnav
