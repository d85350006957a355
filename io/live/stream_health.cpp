#include "io/live/stream_health.h"

#include "core/shape/shape_trust_report.h"
#include "io/files/text_format.h"

namespace flexnav {

namespace {

StreamCondition conditionOf(const StreamProcessorCounts& c, double silent_s) {
  if (!c.running) return StreamCondition::kEnded;
  if (!c.device_open) return StreamCondition::kDeviceGone;
  if (!c.last_frame) return StreamCondition::kWaiting;
  return silent_s >= kSilentAfter_s ? StreamCondition::kSilent : StreamCondition::kStreaming;
}

// "newest shape NOT TRUSTED: tip sigma 80 mm: why; ", or "" while the newest shape is trusted.
std::string doubtedShape(const StreamProcessorCounts& c) {
  if (!c.newest_quality || c.newest_quality->trusted) return "";
  return "newest shape " + describeQuality(*c.newest_quality) + "; ";
}

}  // namespace

StreamHealth streamHealth(const StreamProcessorCounts& c, std::chrono::steady_clock::time_point now) {
  const double silent_s = c.last_frame ? std::chrono::duration<double>(now - *c.last_frame).count() : 0.0;
  StreamHealth health;
  health.condition = conditionOf(c, silent_s);
  const DecoderStats& s = c.stats;
  const std::string counts = formatted("frames %llu, lost %llu, crc errors %llu, reconnects %d",
                                       static_cast<unsigned long long>(s.frames),
                                       static_cast<unsigned long long>(s.dropped_frames),
                                       static_cast<unsigned long long>(s.crc_errors), c.reconnects) +
                             (s.refused() ? formatted(", refused %llu", static_cast<unsigned long long>(s.refused())) : "");
  switch (health.condition) {
    case StreamCondition::kStreaming: health.text = doubtedShape(c) + counts; break;
    case StreamCondition::kWaiting: health.text = "waiting for the device's first frame; " + counts; break;
    case StreamCondition::kSilent: health.text = formatted("no frame for %.1f s; ", silent_s) + counts; break;
    case StreamCondition::kDeviceGone: health.text = "the device hung up, reopening it; " + counts; break;
    case StreamCondition::kEnded: health.text = "stream ended; " + counts; break;
  }
  return health;
}

}  // namespace flexnav
