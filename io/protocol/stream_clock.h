#pragma once
// A stream's time in seconds from its first frame: the device clock within a segment; after a
// reconnect the device clock may start again, so the host receive time places the new segment.
// A late frame keeps its own (earlier) time.
#include <cstdint>

#include "io/protocol/frame_decoder.h"

namespace flexnav {

class StreamClock {
 public:
  /// `new_segment`: the first frame after the device was opened again (the very first frame
  /// always starts one).
  double seconds(const DecodedFrame& frame, std::uint64_t received_unix_us, bool new_segment) {
    if (!started_) first_received_us_ = received_unix_us;
    if (new_segment || !started_) {
      segment_first_us_ = frame.timestamp_us;
      segment_start_s_ = static_cast<double>(received_unix_us - first_received_us_) * 1e-6;
    }
    started_ = true;
    return segment_start_s_ + (static_cast<double>(frame.timestamp_us) - static_cast<double>(segment_first_us_)) * 1e-6;
  }

 private:
  bool started_ = false;
  std::uint64_t first_received_us_ = 0, segment_first_us_ = 0;
  double segment_start_s_ = 0.0;
};

}  // namespace flexnav
