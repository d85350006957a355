#pragma once
// What a wire decoder hands on (docs/protocol.md), and the bookkeeping every decoder of it
// shares: sequence gaps counted as lost frames, late frames flagged out of order, and the
// 32-bit microsecond device clock unwrapped to 64 bits.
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
  std::uint64_t crc_errors = 0;       // binary: CRC-16 mismatch; text: checksum mismatch
  std::uint64_t dropped_frames = 0;   // from sequence gaps
  std::uint64_t out_of_order = 0;
  std::uint64_t resyncs = 0;          // times bytes were skipped to find the next frame
  std::uint64_t bytes_skipped = 0;
  std::uint64_t unsupported = 0;      // frames of a version or type this decoder does not know
  std::uint64_t long_lines = 0;       // text: lines over the maximum length, discarded unread
  std::uint64_t malformed_lines = 0;  // text: a sound checksum over fields that do not parse
};

/// Counts of two streams together (a recording across a reconnect).
DecoderStats sumOf(const DecoderStats& a, const DecoderStats& b);

/// The sequence and clock bookkeeping of one stream, fed every intact frame in arrival order.
class FrameContinuity {
 public:
  /// Sets `frame.out_of_order` and `frame.timestamp_us` (from the device's 32-bit clock) and
  /// counts the frame, its gap or its lateness into `stats`.
  void accept(DecodedFrame& frame, std::uint32_t device_timestamp_us, DecoderStats& stats);

 private:
  bool have_sequence_ = false;
  std::uint16_t last_sequence_ = 0;
  std::uint32_t last_timestamp_ = 0;
  std::uint64_t timestamp_wraps_ = 0;
};

}  // namespace flexnav
