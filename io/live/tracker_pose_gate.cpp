#include "io/live/tracker_pose_gate.h"

#include "core/common/pose_check.h"

namespace flexnav {

std::optional<TrackedPose> TrackerPoseGate::admit(const TrackerTransform& t) {
  switch (transformFault(t.matrix)) {
    case PoseFault::kNone: break;
    case PoseFault::kNotFinite: ++refusals_.not_finite; return std::nullopt;
    case PoseFault::kTooFar: ++refusals_.beyond_1km; return std::nullopt;
    case PoseFault::kNotRigid: ++refusals_.not_rigid; return std::nullopt;
  }
  const std::uint64_t offset_us = t.stamp_unix_us > t.received_unix_us ? t.stamp_unix_us - t.received_unix_us
                                                                         : t.received_unix_us - t.stamp_unix_us;
  if (offset_us > kMaxStampOffset_us) {
    ++refusals_.stamp_off_clock;
    return std::nullopt;
  }
  if (admitted_ > 0 && t.stamp_unix_us == last_stamp_us_) {
    ++refusals_.stamp_repeated;
    return std::nullopt;
  }
  if (admitted_ > 0 && t.stamp_unix_us < last_stamp_us_) ++stamps_back_;
  last_stamp_us_ = t.stamp_unix_us;
  ++admitted_;
  return TrackedPose{t.stamp_unix_us, t.received_unix_us, poseOfTransform(t.matrix)};
}

}  // namespace flexnav
