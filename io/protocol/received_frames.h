#pragma once
// The frames one read of a device completed, with the host time their bytes arrived: what a
// live stream hands on (io/live/device_stream.h) and a live recording stores
// (io/live/live_recording.h).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/protocol/wire_decoder.h"

namespace flexnav {

struct ReceivedFrames {
  std::vector<DecodedFrame> frames;               // completed by the bytes of one read
  std::uint64_t received_unix_us = 0;             // host time those bytes arrived
  std::chrono::steady_clock::time_point received;  // the same instant, for latencies
  bool restarted = false;  // the device was opened again just before: these frames begin a new segment
  bool ended = false;      // the device ended and will not be reopened

  // Host microseconds per device microsecond, as measured over the opening so far (io/live/device_clock.h measures it).
  double host_per_device = 1.0;
  // The host time of the newest frame: the arrival less the delay the reads of the last seconds
  // show it has at least (io/live/device_clock.h measures it); never after the arrival.
  std::uint64_t newest_unix_us = 0;

  /// The host time of frame `k`: a read brings the frames that waited in the port's buffers since
  /// the last one, so each is placed before the newest by its device-clock distance to it; the
  /// arrival itself where the stamps do not increase or lie over a second apart. What the
  /// tracked base is looked up at.
  std::uint64_t frameUnix_us(std::size_t k) const;
};

}  // namespace flexnav
