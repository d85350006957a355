#pragma once
// Decodes the text line mode of the FlexNav wire protocol v1 (docs/protocol.md) from a byte
// stream that cannot be trusted: one `$FN1,...*XX` line per frame. Checks the XOR checksum
// (a mismatch counts as a CRC error), refuses tags it does not know (unsupported), rejects lines
// whose fields do not parse (bad numbers, int16 out of range, wrong field count), discards lines
// over the maximum length unread, resynchronises at the next '$' and shares the sequence and
// clock bookkeeping of FrameDecoder. It never holds more than one maximal line.
#include <cstdint>
#include <string>
#include <vector>

#include "io/protocol/frame_continuity.h"

namespace flexnav {

class TextLineDecoder {
 public:
  /// `sensors`: the count every frame must have (io/protocol/frame_continuity.h); 0: the first frame's.
  explicit TextLineDecoder(std::size_t sensors = 0) : continuity_(sensors) {}

  /// Feeds bytes; returns the frames they complete, in stream order.
  std::vector<DecodedFrame> push(const std::uint8_t* data, std::size_t length);
  const DecoderStats& stats() const { return stats_; }
  /// Bytes of the line read so far: below FLEXNAV_TEXT_LINE_MAX_BYTES, whatever arrives.
  std::size_t bufferedBytes() const { return line_.size(); }

 private:
  void endLine(std::vector<DecodedFrame>& frames);  // at the '\n' of the line in line_
  bool parseFields(const char* begin, const char* end, DecodedFrame& frame, std::uint32_t& timestamp_us) const;
  void skip(std::size_t bytes);

  std::string line_;  // from its '$', without the '\n'; empty between lines
  DecoderStats stats_;
  bool skipping_ = false;
  FrameContinuity continuity_;
};

}  // namespace flexnav
