#include "io/protocol/text_line_decoder.h"

#include <cstring>

#include "flexnav_text_line.h"

namespace flexnav {

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Plain decimal digits (as printf's %u writes them) up to `max`; moves `p` past them.
bool parseUnsigned(const char*& p, const char* end, std::uint64_t max, std::uint64_t& value) {
  const char* start = p;
  value = 0;
  for (; p < end && *p >= '0' && *p <= '9'; ++p) {
    value = 10 * value + static_cast<std::uint64_t>(*p - '0');
    if (value > max) return false;  // also bounds the digits, so it cannot overflow
  }
  return p > start;
}

// An optional '-', then digits (printf's %d); within int16.
bool parseCount(const char*& p, const char* end, std::int16_t& count) {
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  std::uint64_t magnitude = 0;
  if (!parseUnsigned(p, end, negative ? 32768u : 32767u, magnitude)) return false;
  count = static_cast<std::int16_t>(negative ? -static_cast<std::int32_t>(magnitude) : static_cast<std::int32_t>(magnitude));
  return true;
}

bool expect(const char*& p, const char* end, char c) {
  if (p >= end || *p != c) return false;
  ++p;
  return true;
}

}  // namespace

void TextLineDecoder::skip(std::size_t bytes) {
  if (bytes == 0) return;
  if (!skipping_) ++stats_.resyncs;
  skipping_ = true;
  stats_.bytes_skipped += bytes;
}

std::vector<DecodedFrame> TextLineDecoder::push(const std::uint8_t* data, std::size_t length) {
  std::vector<DecodedFrame> frames;
  for (std::size_t i = 0; i < length; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == FLEXNAV_TEXT_START) {  // '$' only ever starts a line: one still open was cut short
      skip(line_.size());
      line_.assign(1, c);
    } else if (line_.empty()) {
      skip(1);  // between lines: garbage, or the rest of a line discarded
    } else if (c == '\n') {
      endLine(frames);
      line_.clear();
    } else {
      line_.push_back(c);
      if (line_.size() + 1 > FLEXNAV_TEXT_LINE_MAX_BYTES) {  // too long even if '\n' came next
        ++stats_.long_lines;
        skip(line_.size());
        line_.clear();
      }
    }
  }
  return frames;
}

void TextLineDecoder::endLine(std::vector<DecodedFrame>& frames) {
  const std::size_t line_bytes = line_.size() + 1;  // with its '\n'
  std::size_t n = line_.size();
  if (n > 0 && line_[n - 1] == '\r') --n;
  // $ body * X X
  const char* text = line_.data();
  if (n < 4 || text[n - 3] != FLEXNAV_TEXT_CHECKSUM_MARK || hexDigit(text[n - 2]) < 0 || hexDigit(text[n - 1]) < 0) {
    skip(line_bytes);  // no checksum: not a line of this protocol
    return;
  }
  const char* body = text + 1;
  const char* body_end = text + n - 3;
  const int sent = 16 * hexDigit(text[n - 2]) + hexDigit(text[n - 1]);
  if (flexnav_text_checksum(body, static_cast<std::size_t>(body_end - body)) != sent) {
    ++stats_.crc_errors;
    skip(line_bytes);
    return;
  }
  const char* comma = static_cast<const char*>(std::memchr(body, ',', static_cast<std::size_t>(body_end - body)));
  const char* tag_end = comma ? comma : body_end;
  if (static_cast<std::size_t>(tag_end - body) != std::strlen(FLEXNAV_TEXT_TAG) ||
      std::memcmp(body, FLEXNAV_TEXT_TAG, std::strlen(FLEXNAV_TEXT_TAG)) != 0) {
    ++stats_.unsupported;
    skip(line_bytes);
    return;
  }
  DecodedFrame frame;
  std::uint32_t timestamp_us = 0;
  if (!parseFields(tag_end, body_end, frame, timestamp_us)) {
    ++stats_.malformed_lines;
    skip(line_bytes);
    return;
  }
  skipping_ = false;
  if (continuity_.accept(frame, timestamp_us, stats_)) frames.push_back(std::move(frame));
}

bool TextLineDecoder::parseFields(const char* p, const char* end, DecodedFrame& frame, std::uint32_t& timestamp_us) const {
  std::uint64_t sequence = 0, timestamp = 0, sensors = 0;
  if (!expect(p, end, ',') || !parseUnsigned(p, end, 0xFFFFu, sequence) || !expect(p, end, ',') ||
      !parseUnsigned(p, end, 0xFFFFFFFFu, timestamp) || !expect(p, end, ',') ||
      !parseUnsigned(p, end, FLEXNAV_MAX_SENSORS, sensors) || sensors == 0)
    return false;
  frame.sequence = static_cast<std::uint16_t>(sequence);
  timestamp_us = static_cast<std::uint32_t>(timestamp);
  frame.sensors.resize(sensors);
  for (auto& axes : frame.sensors)
    for (auto& count : axes)
      if (!expect(p, end, ',') || !parseCount(p, end, count)) return false;
  return p == end;  // exactly 9 counts per sensor, nothing after them
}

}  // namespace flexnav
