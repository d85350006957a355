#include "io/live/base_feed_report.h"

#include "io/files/text_format.h"

namespace flexnav {

nlohmann::json baseFeedJson(const BaseFeedCounts& c) {
  const TrackerPoseRefusals& r = c.refused;
  return {{"poses", c.poses}, {"received", c.received},
          {"refused", {{"not_finite", r.not_finite}, {"beyond_1km", r.beyond_1km}, {"not_rigid", r.not_rigid},
                       {"stamp_off_clock", r.stamp_off_clock}, {"stamp_repeated", r.stamp_repeated}}},
          {"stamps_back", c.stamps_back}, {"connects", c.connects}};
}

std::string refusalSummary(const TrackerPoseRefusals& r) {
  std::string text;
  const auto add = [&](std::uint64_t n, const char* reason) {
    if (n > 0) text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + reason;
  };
  add(r.not_finite, "not finite");
  add(r.beyond_1km, "beyond 1 km");
  add(r.not_rigid, "not rigid");
  add(r.stamp_off_clock, "stamped over 10 s off the host clock");
  add(r.stamp_repeated, "stamped as the one before");
  return text.empty() ? "none refused" : text + " refused";
}

std::optional<std::string> BaseFeedWatch::check(const BaseFeedCounts& c, double now_s) {
  if (!started_) received_s_ = poses_s_ = now_s;
  started_ = true;
  if (c.received != received_) received_s_ = now_s;
  received_ = c.received;
  const bool admitted = c.poses != poses_;
  poses_ = c.poses;
  if (admitted) {
    poses_s_ = now_s;
    if (!warned_) return std::nullopt;
    warned_ = false;
    return formatted("base %s: poses again (%llu so far)", address_.c_str(), static_cast<unsigned long long>(c.poses));
  }
  if (warned_ || received_ == 0) return std::nullopt;
  if (now_s - received_s_ >= quiet_s_) {
    warned_ = true;
    return formatted("base %s: no pose for %.0f s (%s; %llu used, %s)", address_.c_str(), quiet_s_,
                     c.connected ? "connected" : "not connected", static_cast<unsigned long long>(c.poses),
                     refusalSummary(c.refused).c_str());
  }
  // Refusals must have kept coming for the whole quiet time: a tracker that stops just after a
  // refused pose has stopped, and says so above once its poses are quiet_s_ old.
  if (received_s_ - poses_s_ >= quiet_s_) {
    warned_ = true;
    return formatted("base %s: every pose refused for %.0f s (%s)", address_.c_str(), quiet_s_, refusalSummary(c.refused).c_str());
  }
  return std::nullopt;
}

}  // namespace flexnav
