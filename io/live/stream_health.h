#pragma once
// The live stream's health as a client should see it (serve-igtl's STATUS): ready while intact
// frames keep coming; not ready, and why, from 0.5 s without one (a device that hung up, one that
// went silent with its port still open, one not yet heard from) or once the stream ended. While
// streaming, a newest shape not to be trusted leads the text (the stream itself is ready).
#include <chrono>
#include <string>

#include "io/live/stream_processor.h"

namespace flexnav {

constexpr double kSilentAfter_s = 0.5;  // 100 frames at 200 Hz: no device pauses that long and streams

enum class StreamCondition { kStreaming, kWaiting, kSilent, kDeviceGone, kEnded };

struct StreamHealth {
  StreamCondition condition = StreamCondition::kWaiting;
  std::string text;  // "frames 300, lost 0, crc errors 0, reconnects 0", led by what is wrong
  bool ready() const { return condition == StreamCondition::kStreaming; }
};

/// The processor's counts read at `now`.
StreamHealth streamHealth(const StreamProcessorCounts& counts, std::chrono::steady_clock::time_point now);

}  // namespace flexnav
