#include "io/live/live_base_track.h"

#include <algorithm>

#include "core/common/pose_track.h"

namespace flexnav {

namespace {

constexpr std::uint64_t kKept_us = 10'000'000;

}  // namespace

void LiveBaseTrack::add(std::uint64_t unix_us, const Pose& pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  while (!poses_.empty() && poses_.back().first >= unix_us) poses_.pop_back();
  poses_.emplace_back(unix_us, pose);
  while (poses_.front().first + kKept_us < unix_us) poses_.pop_front();
}

std::optional<Pose> LiveBaseTrack::at(std::uint64_t unix_us) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (poses_.empty()) return std::nullopt;
  const auto after = std::upper_bound(poses_.begin(), poses_.end(), unix_us,
                                      [](std::uint64_t t, const auto& p) { return t < p.first; });
  if (after == poses_.end()) return poses_.back().second;
  if (after == poses_.begin()) return after->second;
  const auto before = std::prev(after);
  return interpolatePose(before->second, after->second,
                         static_cast<double>(unix_us - before->first) / static_cast<double>(after->first - before->first));
}

std::size_t LiveBaseTrack::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return poses_.size();
}

}  // namespace flexnav
