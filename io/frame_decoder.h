#pragma once
// Decodes the FlexNav wire protocol v1 (docs/protocol.md) from a byte stream that cannot be
// trusted: finds the sync word, rejects versions and sizes it does not know, checks the CRC,
// resynchronises after garbage, counts CRC errors, frames lost (sequence gaps) and frames out
// of order, and unwraps the 32-bit microsecond timestamp. Its buffer never exceeds two frames.
#include <array>
#include <cstdint>
#include <vector>

namespace flexnav {

struct DecodedFrame {
  std::uint16_t sequence = 0;
  std::uint64_t timestamp_us = 0;  // unwrapped: counts across the 71.6 min wrap of the device clock
  std::vector<std::array<std::int16_t, 9>> sensors;  // ax ay az gx gy gz mx my mz, raw counts
  bool out_of_order = false;
};

struct DecoderStats {
  std::uint64_t frames = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t dropped_frames = 0;   // from sequence gaps
  std::uint64_t out_of_order = 0;
  std::uint64_t resyncs = 0;          // times bytes were skipped to find the next frame
  std::uint64_t bytes_skipped = 0;
  std::uint64_t unsupported = 0;      // frames of a version or type this decoder does not know
};

class FrameDecoder {
 public:
  /// Feeds bytes; returns the frames they complete, in stream order.
  std::vector<DecodedFrame> push(const std::uint8_t* data, std::size_t length);
  const DecoderStats& stats() const { return stats_; }

 private:
  bool decodeOne(DecodedFrame& frame);  // from the buffer's front; false when more bytes are needed
  void skip(std::size_t bytes);
  DecodedFrame parse(std::size_t sensors);

  std::vector<std::uint8_t> buffer_;
  DecoderStats stats_;
  bool skipping_ = false;
  bool have_sequence_ = false;
  std::uint16_t last_sequence_ = 0;
  std::uint32_t last_timestamp_ = 0;
  std::uint64_t timestamp_wraps_ = 0;
};

}  // namespace flexnav
