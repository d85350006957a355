#include "io/protocol/wire_decoder.h"

#include <stdexcept>

namespace flexnav {

WireFormat parseWireFormat(const std::string& name) {
  if (name == "auto") return WireFormat::kAuto;
  if (name == "binary") return WireFormat::kBinary;
  if (name == "text") return WireFormat::kText;
  throw std::invalid_argument("unknown wire format '" + name + "' (binary, text or auto)");
}

const char* wireFormatName(WireFormat format) {
  switch (format) {
    case WireFormat::kAuto: return "auto";
    case WireFormat::kBinary: return "binary";
    case WireFormat::kText: return "text";
  }
  return "?";
}

std::vector<DecodedFrame> WireDecoder::push(const std::uint8_t* data, std::size_t length) {
  if (format_ == WireFormat::kBinary) return binary_.push(data, length);
  if (format_ == WireFormat::kText) return text_.push(data, length);
  std::vector<DecodedFrame> binary = binary_.push(data, length);
  std::vector<DecodedFrame> text = text_.push(data, length);
  if (binary.empty() && text.empty()) return {};
  // Text is ASCII, never the sync byte 0xA5, and binary samples hardly ever spell a whole sound
  // `$FN1` line: the decoder with more frames wins, binary on a tie.
  if (text.size() > binary.size()) {
    format_ = WireFormat::kText;
    return text;
  }
  format_ = WireFormat::kBinary;
  return binary;
}

}  // namespace flexnav
