#pragma once
// Decodes the FlexNav wire protocol v1 (docs/protocol.md) from a byte stream that cannot be
// trusted: finds the sync word, rejects versions and sizes it does not know, checks the CRC,
// resynchronises after garbage, counts CRC errors, frames lost (sequence gaps) and frames out
// of order, unwraps the 32-bit microsecond timestamp, and refuses the intact frames that lie
// (io/protocol/frame_continuity.h). Its buffer never exceeds two frames.
#include <cstdint>
#include <vector>

#include "io/protocol/frame_continuity.h"

namespace flexnav {

class FrameDecoder {
 public:
  /// `sensors`: the count every frame must have (io/protocol/frame_continuity.h); 0: the first frame's.
  explicit FrameDecoder(std::size_t sensors = 0) : continuity_(sensors) {}

  /// Feeds bytes; returns the frames they complete, in stream order.
  std::vector<DecodedFrame> push(const std::uint8_t* data, std::size_t length);
  const DecoderStats& stats() const { return stats_; }

 private:
  bool decodeOne(DecodedFrame& frame);  // from the buffer's front; false when more bytes are needed
  void skip(std::size_t bytes);
  bool parse(std::size_t sensors, DecodedFrame& frame);  // false: continuity refused it

  std::vector<std::uint8_t> buffer_;
  DecoderStats stats_;
  bool skipping_ = false;
  FrameContinuity continuity_;
};

}  // namespace flexnav
