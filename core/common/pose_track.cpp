#include "core/common/pose_track.h"

#include <algorithm>
#include <stdexcept>

namespace flexnav {

PoseTrack::PoseTrack(std::vector<std::pair<double, Pose>> poses) : poses_(std::move(poses)) {
  for (size_t i = 1; i < poses_.size(); ++i)
    if (!(poses_[i].first > poses_[i - 1].first)) throw std::invalid_argument("pose times must increase");
}

Pose PoseTrack::at(double t_s) const {
  if (poses_.empty()) throw std::invalid_argument("no poses");
  if (t_s <= poses_.front().first) return poses_.front().second;
  if (t_s >= poses_.back().first) return poses_.back().second;
  const auto after = std::upper_bound(poses_.begin(), poses_.end(), t_s,
                                      [](double t, const std::pair<double, Pose>& p) { return t < p.first; });
  const auto& [t1, p1] = *after;
  const auto& [t0, p0] = *(after - 1);
  return interpolatePose(p0, p1, (t_s - t0) / (t1 - t0));
}

PoseTrack trackOfStamps(const std::vector<TrackedPose>& tracked) {
  std::vector<std::pair<double, Pose>> poses;
  for (const TrackedPose& p : tracked) {
    while (!poses.empty() && poses.back().first >= p.unix_us * 1e-6) poses.pop_back();  // stamped ahead of this one
    poses.emplace_back(p.unix_us * 1e-6, p.pose);
  }
  return poses.empty() ? PoseTrack() : PoseTrack(std::move(poses));
}

Pose interpolatePose(const Pose& a, const Pose& b, double f) {
  return {a.position_mm + f * (b.position_mm - a.position_mm), a.orientation.slerp(f, b.orientation)};
}

}  // namespace flexnav
