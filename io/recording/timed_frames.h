#pragma once
// A recording's frames with their stream times (io/protocol/stream_clock.h), as the exports write
// them: a frame whose time is not after the last one's (a late frame, a new segment placed by a
// host clock that lags) is passed over and counted, so the times always increase.
#include <cstdint>

#include "io/protocol/stream_clock.h"
#include "io/recording/recording.h"

namespace flexnav {

class TimedFrames {
 public:
  explicit TimedFrames(RecordingReader& reader) : reader_(reader) {}

  /// The next frame whose time is after the last; false at the recording's end.
  bool next(DecodedFrame& frame, double& t_s);
  std::uint64_t passedOver() const { return passed_over_; }

 private:
  RecordingReader& reader_;
  StreamClock clock_;
  int segment_ = 0;
  bool started_ = false;
  double last_t_s_ = 0.0;
  std::uint64_t passed_over_ = 0;
};

}  // namespace flexnav
