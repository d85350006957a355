#include "io/recording/recording_timing.h"

namespace flexnav {

namespace {

// The device-clock span of the frames, segment by segment.
struct ClockSpan {
  double seconds = 0.0;
  int segments = 0;  // with frames
  int segment = -1;
  std::uint64_t first_us = 0, last_us = 0;

  void add(const DecodedFrame& frame, int in_segment) {
    if (frame.out_of_order) return;  // late frames do not stretch the span
    if (in_segment != segment) {
      close();
      segment = in_segment;
      first_us = frame.timestamp_us;
      ++segments;
    }
    last_us = frame.timestamp_us;
  }
  void close() {
    if (segment >= 0 && last_us > first_us) seconds += static_cast<double>(last_us - first_us) * 1e-6;
    segment = -1;
  }
};

}  // namespace

RecordingTiming readRecordingTiming(RecordingReader& reader) {
  DecodedFrame frame;
  ClockSpan span;
  while (reader.nextFrame(frame)) span.add(frame, reader.segment());
  span.close();
  const DecoderStats stored = reader.storedStats();
  RecordingTiming timing;
  timing.span_s = span.seconds;
  timing.segments = span.segments;
  // Sample intervals within the segments: every frame the device sent counts, the lost ones too.
  const double intervals = static_cast<double>(stored.frames - stored.out_of_order + stored.dropped_frames) - span.segments;
  timing.rate_hz = span.seconds > 0.0 ? intervals / span.seconds : 0.0;
  timing.duration_s = timing.rate_hz > 0.0 ? span.seconds + span.segments / timing.rate_hz : 0.0;
  return timing;
}

}  // namespace flexnav
