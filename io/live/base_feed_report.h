#pragma once
// How the tracked base fared, told to a person: its counts as JSON for a command's summary, and a
// warning line when its poses stop (none for 2 s after some came) or every one is refused for
// 2 s, then a line when they come again. So `base_poses: 0` never stands without its reason.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/live/base_feed.h"

namespace flexnav {

/// {"poses", "received", "refused": {"not_finite", ...}, "stamps_back", "connects"}.
nlohmann::json baseFeedJson(const BaseFeedCounts& counts);

/// "2 not rigid, 1 stamped off the clock" (the non-zero reasons), "none refused".
std::string refusalSummary(const TrackerPoseRefusals& refused);

class BaseFeedWatch {
 public:
  explicit BaseFeedWatch(std::string address, double quiet_s = 2.0) : address_(std::move(address)), quiet_s_(quiet_s) {}

  /// The line to print now, if any; `now_s` on any steady clock, the counts as they are then.
  std::optional<std::string> check(const BaseFeedCounts& counts, double now_s);

 private:
  std::string address_;
  double quiet_s_;
  bool started_ = false, warned_ = false;
  std::uint64_t received_ = 0, poses_ = 0;
  double received_s_ = 0.0, poses_s_ = 0.0;  // when each count last grew
};

}  // namespace flexnav
