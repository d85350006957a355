#include "io/recording/timed_frames.h"

namespace flexnav {

bool TimedFrames::next(DecodedFrame& frame, double& t_s) {
  std::uint64_t received_us = 0;
  while (reader_.nextFrame(frame, &received_us)) {
    t_s = clock_.seconds(frame, received_us, reader_.segment() != segment_);
    segment_ = reader_.segment();
    if (started_ && t_s <= last_t_s_) {
      ++passed_over_;
      continue;
    }
    started_ = true;
    last_t_s_ = t_s;
    return true;
  }
  return false;
}

}  // namespace flexnav
