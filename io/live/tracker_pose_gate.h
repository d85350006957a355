#pragma once
// Where a tracker's poses enter the live path and the recording: each TRANSFORM as it came
// (io/igtl/igtl_pose_receiver.h) becomes a pose only when it is one (core/common/pose_check.h:
// finite, within 1 km, rigid) and its stamp lies within 10 s of the host clock at its arrival
// (a stamp years ahead would otherwise hold the live base where it was), and it is not the last
// one's again. Every refusal is counted by its reason; stamps that go back are counted too (the
// track drops the poses stamped after it: io/live/live_base_track.h).
#include <cstdint>
#include <optional>

#include "core/common/pose_track.h"
#include "io/igtl/igtl_pose_receiver.h"

namespace flexnav {

constexpr std::uint64_t kMaxStampOffset_us = 10'000'000;

struct TrackerPoseRefusals {
  std::uint64_t not_finite = 0;
  std::uint64_t beyond_1km = 0;
  std::uint64_t not_rigid = 0;        // a zero, scaled or sheared matrix
  std::uint64_t stamp_off_clock = 0;  // stamped over 10 s from the host's clock at its arrival
  std::uint64_t stamp_repeated = 0;   // the last admitted pose's stamp again
  std::uint64_t total() const { return not_finite + beyond_1km + not_rigid + stamp_off_clock + stamp_repeated; }
};

class TrackerPoseGate {
 public:
  /// The pose of `transform`; none, counted, when it is refused.
  std::optional<TrackedPose> admit(const TrackerTransform& transform);
  const TrackerPoseRefusals& refusals() const { return refusals_; }
  std::uint64_t admitted() const { return admitted_; }
  /// Admitted poses stamped before the one admitted before them.
  std::uint64_t stampsBack() const { return stamps_back_; }

 private:
  TrackerPoseRefusals refusals_;
  std::uint64_t admitted_ = 0, stamps_back_ = 0;
  std::uint64_t last_stamp_us_ = 0;
};

}  // namespace flexnav
