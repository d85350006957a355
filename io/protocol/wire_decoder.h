#pragma once
// Either form of the wire protocol v1 (docs/protocol.md): binary frames or text lines, named, or
// found out from the stream itself.
#include <cstdint>
#include <string>
#include <vector>

#include "io/protocol/frame_decoder.h"
#include "io/protocol/text_line_decoder.h"

namespace flexnav {

enum class WireFormat { kAuto, kBinary, kText };

/// "auto", "binary", "text"; anything else throws std::invalid_argument.
WireFormat parseWireFormat(const std::string& name);
const char* wireFormatName(WireFormat format);

/// With kAuto, both decoders read the stream until one of them decodes an intact frame (its CRC
/// or checksum sound): that settles the format for the rest of the stream, and the counts are
/// that decoder's, from the first byte.
class WireDecoder {
 public:
  /// `sensors`: the count every frame must have (io/protocol/frame_continuity.h); 0: the first frame's.
  explicit WireDecoder(WireFormat format = WireFormat::kAuto, std::size_t sensors = 0)
      : format_(format), binary_(sensors), text_(sensors) {}

  /// Feeds bytes; returns the frames they complete, in stream order.
  std::vector<DecodedFrame> push(const std::uint8_t* data, std::size_t length);
  /// The settled decoder's counts; before that, the binary decoder's.
  const DecoderStats& stats() const { return format_ == WireFormat::kText ? text_.stats() : binary_.stats(); }
  /// kAuto until a frame settled it.
  WireFormat format() const { return format_; }

 private:
  WireFormat format_;
  FrameDecoder binary_;
  TextLineDecoder text_;
};

}  // namespace flexnav
