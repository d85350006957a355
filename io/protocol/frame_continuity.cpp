#include "io/protocol/frame_continuity.h"

namespace flexnav {

DecoderStats sumOf(const DecoderStats& a, const DecoderStats& b) {
  DecoderStats s;
  s.frames = a.frames + b.frames;
  s.crc_errors = a.crc_errors + b.crc_errors;
  s.dropped_frames = a.dropped_frames + b.dropped_frames;
  s.out_of_order = a.out_of_order + b.out_of_order;
  s.resyncs = a.resyncs + b.resyncs;
  s.bytes_skipped = a.bytes_skipped + b.bytes_skipped;
  s.unsupported = a.unsupported + b.unsupported;
  s.long_lines = a.long_lines + b.long_lines;
  s.malformed_lines = a.malformed_lines + b.malformed_lines;
  return s;
}

void FrameContinuity::accept(DecodedFrame& f, std::uint32_t t, DecoderStats& stats) {
  f.out_of_order = false;
  if (have_sequence_) {
    const std::uint16_t gap = static_cast<std::uint16_t>(f.sequence - last_sequence_ - 1);
    if (gap >= 0x8000u) {  // behind the last one: late, not lost
      f.out_of_order = true;
      ++stats.out_of_order;
      if (stats.dropped_frames > 0) --stats.dropped_frames;  // it was counted lost in its gap
    } else {
      stats.dropped_frames += gap;
    }
  }
  if (!f.out_of_order) {
    if (have_sequence_ && t < last_timestamp_ && last_timestamp_ - t > 0x80000000u) ++timestamp_wraps_;
    last_sequence_ = f.sequence;
    last_timestamp_ = t;
    have_sequence_ = true;
  }
  f.timestamp_us = (timestamp_wraps_ << 32) + t;
  ++stats.frames;
}

}  // namespace flexnav
