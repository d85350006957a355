#include "io/protocol/frame_continuity.h"

namespace flexnav {

namespace {

constexpr std::uint32_t kMaxStep_us = 5'000'000;  // a device silent longer hangs up, or starts afresh
constexpr std::uint16_t kBehind = 0x8000;         // a sequence gap this large is a frame behind the last
constexpr std::uint16_t kMaxLate = 64;            // a late frame is at most this far behind
constexpr std::uint16_t kMaxRefusedGap = 64;      // refused frames this close follow each other

bool steppedOn(std::uint32_t step_us) { return step_us > 0 && step_us <= kMaxStep_us; }

}  // namespace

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
  s.wrong_sensors = a.wrong_sensors + b.wrong_sensors;
  s.time_backwards = a.time_backwards + b.time_backwards;
  s.time_leaps = a.time_leaps + b.time_leaps;
  s.sequence_jumps = a.sequence_jumps + b.sequence_jumps;
  s.clock_restarts = a.clock_restarts + b.clock_restarts;
  return s;
}

bool FrameContinuity::accept(DecodedFrame& f, std::uint32_t t, DecoderStats& stats) {
  f.out_of_order = false;
  f.clock_restarted = false;
  if (sensors_ == 0) sensors_ = f.sensors.size();
  const bool wrong_sensors = f.sensors.size() != sensors_;
  const auto gap = static_cast<std::uint16_t>(f.sequence - last_.sequence - 1);
  const std::uint32_t step_us = t - last_.timestamp_us;  // mod 2^32: a clock that wrapped steps on
  const bool backwards = step_us >= 0x80000000u;
  const bool late = have_sequence_ && backwards && static_cast<std::uint16_t>(last_.sequence - f.sequence) <= kMaxLate &&
                    last_.timestamp_us - t <= kMaxStep_us;
  if (wrong_sensors || (have_sequence_ && !late && !steppedOn(step_us))) {
    if (!startsAfresh(f, t, wrong_sensors, backwards, stats)) return false;
    ++stats.clock_restarts;
    sensors_ = f.sensors.size();
    have_sequence_ = false;
    period_us_ = 0;
    place(f, t, 0, stats);
    f.clock_restarted = true;
    return true;
  }
  if (late) {  // a little behind the last one in sequence and time: late, not lost
    f.out_of_order = true;
    ++stats.out_of_order;
    if (stats.dropped_frames > 0) --stats.dropped_frames;  // it was counted lost in its gap
    f.timestamp_us = (timestamp_wraps_ << 32) + t;
    ++stats.frames;
    return true;
  }
  place(f, t, gap, stats);
  return true;
}

// A frame kept in order; `gap` frames missing since the last.
void FrameContinuity::place(DecodedFrame& f, std::uint32_t t, std::uint16_t gap, DecoderStats& stats) {
  if (have_sequence_) {
    const std::uint32_t step_us = t - last_.timestamp_us;
    if (t < last_.timestamp_us) ++timestamp_wraps_;
    // Lost frames take the clock's time with them; a sequence that jumps on one step does not.
    const bool jumped = gap >= kBehind || (gap > 0 && period_us_ > 0 &&
                                           2ull * step_us < (static_cast<std::uint64_t>(gap) + 1) * period_us_);
    if (jumped) ++stats.sequence_jumps;
    else stats.dropped_frames += gap;
    if (gap == 0) period_us_ = step_us;
  }
  last_ = {f.sequence, t, f.sensors.size()};
  have_sequence_ = true;
  refused_in_a_row_ = 0;
  f.timestamp_us = (timestamp_wraps_ << 32) + t;
  ++stats.frames;
}

// A refused frame, counted by its reason; true instead when it and the one refused before agree
// with each other: the stream starts afresh there.
bool FrameContinuity::startsAfresh(const DecodedFrame& f, std::uint32_t t, bool wrong_sensors, bool backwards,
                                   DecoderStats& stats) {
  const bool follows = refused_in_a_row_ > 0 && f.sensors.size() == last_refused_.sensors &&
                       static_cast<std::uint16_t>(f.sequence - last_refused_.sequence - 1) < kMaxRefusedGap &&
                       steppedOn(t - last_refused_.timestamp_us);
  refused_in_a_row_ = follows ? refused_in_a_row_ + 1 : 1;
  last_refused_ = {f.sequence, t, f.sensors.size()};
  if (refused_in_a_row_ >= 2 && (!wrong_sensors || !sensors_given_)) return true;  // the instrument's count stays
  if (wrong_sensors) ++stats.wrong_sensors;
  else if (backwards) ++stats.time_backwards;
  else ++stats.time_leaps;
  return false;
}

}  // namespace flexnav
