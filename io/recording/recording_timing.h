#pragma once
// A recording's time on the device clock (`flexnav info`): the frames' span segment by segment
// (a reconnect starts a new clock; late frames do not stretch it), and the sample rate and
// duration that follow, counting every frame the device sent, the lost ones too.
#include "io/recording/recording.h"

namespace flexnav {

struct RecordingTiming {
  double span_s = 0.0;      // each segment's first to last frame, summed
  int segments = 0;         // with frames
  double rate_hz = 0.0;     // sample intervals within the segments over their span; 0 without one
  double duration_s = 0.0;  // the span and one sample interval a segment; 0 without a rate
};

/// Reads `reader` to its end (its counts are then the whole recording's).
RecordingTiming readRecordingTiming(RecordingReader& reader);

}  // namespace flexnav
