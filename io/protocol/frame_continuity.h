#pragma once
// What a wire decoder hands on (docs/protocol.md), and the bookkeeping every decoder of it
// shares: sequence gaps counted as lost frames, late frames flagged out of order, the 32-bit
// microsecond device clock unwrapped to 64 bits, and the frames that lie refused and counted: a
// sensor count not the stream's, a clock that goes back or leaps over 5 s. A sequence that jumps
// while the clock steps on as usual is counted and kept (the samples are sound; only their number
// is not). Two frames in a row that agree with each other and not with the stream start it
// afresh there (a device restarted behind an open port, or a first frame that lied).
#include <array>
#include <cstdint>
#include <vector>

namespace flexnav {

struct DecodedFrame {
  std::uint16_t sequence = 0;
  std::uint64_t timestamp_us = 0;  // unwrapped: counts across the 71.6 min wrap of the device clock
  std::vector<std::array<std::int16_t, 9>> sensors;  // ax ay az gx gy gz mx my mz, raw counts
  bool out_of_order = false;
  bool clock_restarted = false;  // the stream's sequence and clock start afresh at this frame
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
  std::uint64_t wrong_sensors = 0;    // intact frames refused: a sensor count not the stream's
  std::uint64_t time_backwards = 0;   // intact frames refused: stamped before the frame before them
  std::uint64_t time_leaps = 0;       // intact frames refused: stamped over 5 s after the frame before them
  std::uint64_t sequence_jumps = 0;   // kept: the sequence jumped while the clock stepped on as usual
  std::uint64_t clock_restarts = 0;   // kept: the stream started afresh (see FrameContinuity)
  std::uint64_t refused() const { return wrong_sensors + time_backwards + time_leaps; }
};

/// Counts of two streams together (a recording across a reconnect).
DecoderStats sumOf(const DecoderStats& a, const DecoderStats& b);

/// The sequence and clock bookkeeping of one stream, fed every intact frame in arrival order.
class FrameContinuity {
 public:
  /// `sensors`: the count every frame must have (the instrument's); 0: the first frame's.
  explicit FrameContinuity(std::size_t sensors = 0) : sensors_(sensors), sensors_given_(sensors > 0) {}

  /// Whether to keep the frame. Sets `frame.out_of_order`, `frame.clock_restarted` and
  /// `frame.timestamp_us` (from the device's 32-bit clock) and counts the frame, its gap, its
  /// lateness or its refusal into `stats`.
  bool accept(DecodedFrame& frame, std::uint32_t device_timestamp_us, DecoderStats& stats);

 private:
  struct Mark {
    std::uint16_t sequence = 0;
    std::uint32_t timestamp_us = 0;
    std::size_t sensors = 0;
  };
  bool startsAfresh(const DecodedFrame& frame, std::uint32_t t, bool wrong_sensors, bool backwards, DecoderStats& stats);
  void place(DecodedFrame& frame, std::uint32_t t, std::uint16_t gap, DecoderStats& stats);

  std::size_t sensors_;
  bool sensors_given_;
  bool have_sequence_ = false;
  Mark last_;                   // the newest frame kept in order
  std::uint32_t period_us_ = 0; // the clock's step between the last two frames in a row, 0: unknown
  std::uint64_t timestamp_wraps_ = 0;
  int refused_in_a_row_ = 0;    // refused frames since the last kept, each following the one before
  Mark last_refused_;
};

}  // namespace flexnav
