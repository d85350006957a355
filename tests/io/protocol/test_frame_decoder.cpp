// The wire protocol: the firmware's C encoder against FlexNav's decoder, on clean, corrupted,
// gapped, reordered and garbage streams.
#include <gtest/gtest.h>

#include <random>

#include "flexnav_frame.h"
#include "io/protocol/frame_decoder.h"

using namespace flexnav;

namespace {

std::vector<std::uint8_t> frame(std::uint16_t sequence, std::uint32_t t_us, int sensors, int salt = 0) {
  std::vector<std::int16_t> samples(sensors * 9);
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = static_cast<std::int16_t>((i * 37 + sequence * 11 + salt) % 65536 - 32768);
  std::vector<std::uint8_t> out(FLEXNAV_MAX_FRAME_BYTES);
  out.resize(flexnav_encode_frame(out.data(), out.size(), sequence, t_us, static_cast<std::uint8_t>(sensors), samples.data()));
  return out;
}

std::vector<std::uint8_t> stream(int frames, int sensors, std::uint16_t first = 0) {
  std::vector<std::uint8_t> s;
  for (int k = 0; k < frames; ++k) {
    const auto f = frame(static_cast<std::uint16_t>(first + k), 5000u * k, sensors);
    s.insert(s.end(), f.begin(), f.end());
  }
  return s;
}

std::vector<DecodedFrame> decodeAll(FrameDecoder& d, const std::vector<std::uint8_t>& bytes) {
  return d.push(bytes.data(), bytes.size());
}

}  // namespace

TEST(WireProtocol, CrcAndEncoderLimits) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(flexnav_crc16(check, sizeof check), 0x29B1);  // the CRC-16/CCITT-FALSE check value
  std::int16_t samples[9 * 65] = {};
  std::uint8_t out[FLEXNAV_MAX_FRAME_BYTES + 32];
  EXPECT_EQ(flexnav_encode_frame(out, sizeof out, 0, 0, 0, samples), 0u);
  EXPECT_EQ(flexnav_encode_frame(out, sizeof out, 0, 0, 65, samples), 0u);
  EXPECT_EQ(flexnav_encode_frame(out, 20, 0, 0, 32, samples), 0u);
  EXPECT_EQ(flexnav_encode_frame(out, sizeof out, 0, 0, 32, samples), FLEXNAV_FRAME_BYTES(32));
}

TEST(WireProtocol, CleanStreamDecodesEveryFrameExactly) {
  FrameDecoder d;
  const auto frames = decodeAll(d, stream(200, 32));
  ASSERT_EQ(frames.size(), 200u);
  EXPECT_EQ(frames[17].sequence, 17);
  EXPECT_EQ(frames[17].timestamp_us, 17u * 5000u);
  ASSERT_EQ(frames[17].sensors.size(), 32u);
  EXPECT_EQ(frames[17].sensors[3][4], static_cast<std::int16_t>(((3 * 9 + 4) * 37 + 17 * 11) % 65536 - 32768));
  const DecoderStats& s = d.stats();
  EXPECT_EQ(s.frames, 200u);
  EXPECT_EQ(s.crc_errors + s.dropped_frames + s.out_of_order + s.resyncs + s.unsupported, 0u);
}

TEST(WireProtocol, ByteByByteGivesTheSameFrames) {
  FrameDecoder d;
  const auto bytes = stream(20, 8);
  size_t count = 0;
  for (std::uint8_t b : bytes) count += d.push(&b, 1).size();
  EXPECT_EQ(count, 20u);
}

TEST(WireProtocol, CorruptedFramesAreCountedAndTheRestDecoded) {
  std::vector<std::uint8_t> bytes;
  std::mt19937_64 rng(1);
  int corrupted = 0;
  for (int k = 0; k < 1000; ++k) {
    auto f = frame(static_cast<std::uint16_t>(k), 5000u * k, 32);
    if (k % 100 == 50) {  // 1 % of frames: one payload byte flipped in transit
      f[40 + rng() % 400] ^= 0x10;
      ++corrupted;
    }
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  FrameDecoder d;
  const auto frames = decodeAll(d, bytes);
  EXPECT_EQ(frames.size(), 1000u - corrupted);
  EXPECT_EQ(d.stats().crc_errors, static_cast<std::uint64_t>(corrupted));
  EXPECT_EQ(d.stats().dropped_frames, static_cast<std::uint64_t>(corrupted));  // each shows as a sequence gap
}

TEST(WireProtocol, GarbageGapsReorderingAndWraps) {
  std::vector<std::uint8_t> bytes = {0x00, 0xA5, 0x13, 0x5A, 0xFF, 0xA5};  // noise, with half a sync word
  const auto append = [&](const std::vector<std::uint8_t>& f) { bytes.insert(bytes.end(), f.begin(), f.end()); };
  append(frame(65534, 0xFFFFF000u, 4));
  append(frame(65535, 0xFFFFFF00u, 4));
  append(frame(0, 0x00000100u, 4));  // sequence and device clock both wrap
  append(frame(1, 0x00001100u, 4));
  append(frame(4, 0x00004100u, 4));  // 2 and 3 lost
  append(frame(6, 0x00006100u, 4));
  append(frame(5, 0x00005100u, 4));  // late
  std::vector<std::uint8_t> future = frame(7, 0x00007100u, 4);
  future[2] = 2;  // a version this decoder does not know
  append(future);
  append(frame(8, 0x00008100u, 4));
  FrameDecoder d;
  const auto frames = decodeAll(d, bytes);
  ASSERT_EQ(frames.size(), 8u);
  EXPECT_EQ(frames[2].timestamp_us, (1ull << 32) + 0x100u);
  EXPECT_TRUE(frames[6].out_of_order);
  EXPECT_EQ(d.stats().out_of_order, 1u);
  EXPECT_EQ(d.stats().dropped_frames, 3u);  // 2, 3 and the unsupported 7
  EXPECT_EQ(d.stats().unsupported, 1u);
  EXPECT_GE(d.stats().resyncs, 2u);
}

TEST(WireProtocol, RandomBytesNeverCrashOrDecode) {
  std::mt19937_64 rng(2);
  std::vector<std::uint8_t> noise(1 << 20);
  for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
  FrameDecoder d;
  const auto frames = decodeAll(d, noise);
  EXPECT_LE(frames.size(), 1u);  // a random CRC match is a 1 in 65,536 event per candidate
  EXPECT_GT(d.stats().bytes_skipped, noise.size() / 2);
  // And a real frame after the noise still comes through (two, in case the noise left the
  // decoder waiting on a long false header that swallows the first).
  std::vector<std::uint8_t> real = frame(9, 123, 2);
  const auto second = frame(10, 456, 2);
  real.insert(real.end(), second.begin(), second.end());
  const auto after = d.push(real.data(), real.size());
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(after.back().sequence, 10);
}

namespace {

struct Sent {
  std::uint16_t sequence;
  std::uint32_t t_us;
  int sensors;
};

std::vector<DecodedFrame> decodeSent(FrameDecoder& d, const std::vector<Sent>& sent) {
  std::vector<std::uint8_t> bytes;
  for (const Sent& s : sent) {
    const auto f = frame(s.sequence, s.t_us, s.sensors);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  return decodeAll(d, bytes);
}

}  // namespace

// Intact frames that lie: a sensor count not the stream's (64, 1, 33 among 32) and clocks that go
// back or leap are refused and counted; the frames around them come through untouched.
TEST(WireProtocol, FramesOfAnotherSensorCountOrAClockThatGoesBackAreRefusedAndCounted) {
  std::vector<Sent> sent;
  for (int k = 0; k < 100; ++k) sent.push_back({static_cast<std::uint16_t>(k), 5000u * k, 32});
  sent[20].sensors = 64;
  sent[21].sensors = 1;
  sent[40].sensors = 33;
  sent[60].t_us = 5000u * 30;       // back 150 ms
  sent[70].t_us = 5000u * 70 - 1'000'000'000u;  // back 1000 s: no wrap of the 32-bit clock
  sent[80].t_us = 5000u * 80 + 2'000'000'000u;  // 2000 s on
  FrameDecoder d;
  const auto frames = decodeSent(d, sent);
  ASSERT_EQ(frames.size(), 94u);
  const DecoderStats& s = d.stats();
  EXPECT_EQ(s.wrong_sensors, 3u);
  EXPECT_EQ(s.time_backwards, 2u);
  EXPECT_EQ(s.time_leaps, 1u);
  EXPECT_EQ(s.refused(), 6u);
  EXPECT_EQ(s.frames, 94u);
  EXPECT_EQ(s.dropped_frames, 6u);  // each refused frame leaves a gap in the sequence
  EXPECT_EQ(s.sequence_jumps + s.clock_restarts + s.out_of_order, 0u);
  for (std::size_t k = 1; k < frames.size(); ++k) EXPECT_GT(frames[k].timestamp_us, frames[k - 1].timestamp_us);
  EXPECT_EQ(frames.back().timestamp_us, 5000u * 99);
}

// The instrument's count is the stream's from its first frame: a first frame of 33 among 32
// refuses only itself.
TEST(WireProtocol, TheInstrumentsSensorCountHoldsFromTheFirstFrame) {
  std::vector<Sent> sent = {{0, 0, 33}, {1, 5000, 32}, {2, 10000, 32}, {3, 15000, 8}, {4, 20000, 8}, {5, 25000, 8}};
  FrameDecoder given(32);
  EXPECT_EQ(decodeSent(given, sent).size(), 2u);
  EXPECT_EQ(given.stats().wrong_sensors, 4u);
  EXPECT_EQ(given.stats().clock_restarts, 0u);
  FrameDecoder first;  // no instrument: the first frame's count, until two frames in a row agree on another
  const auto frames = decodeSent(first, sent);
  ASSERT_EQ(frames.size(), 4u);  // 0 kept; 1 refused, 2 starts afresh with 32; 3 refused, 4 afresh with 8; 5
  EXPECT_EQ(first.stats().clock_restarts, 2u);
  EXPECT_TRUE(frames[1].clock_restarted);
}

// A sequence that jumps on every frame while the clock steps 5 ms: counted as jumps, never as
// thousands of lost frames, and the frames kept. Lost frames (the clock moved with them) stay lost.
TEST(WireProtocol, ASequenceThatJumpsIsNoLostFrames) {
  std::vector<Sent> sent;
  std::mt19937 rng(4);
  for (int k = 0; k < 10; ++k) sent.push_back({static_cast<std::uint16_t>(k), 5000u * k, 4});
  for (int k = 10; k < 60; ++k) sent.push_back({static_cast<std::uint16_t>(rng()), 5000u * k, 4});
  FrameDecoder d;
  const auto frames = decodeSent(d, sent);
  EXPECT_EQ(frames.size(), 60u);
  EXPECT_GE(d.stats().sequence_jumps, 45u);  // a random step of 1 or a late-looking one is no jump
  EXPECT_LT(d.stats().dropped_frames, 10u);
  FrameDecoder lost;
  decodeSent(lost, {{0, 0, 4}, {1, 5000, 4}, {2, 10000, 4}, {300, 1500000, 4}, {301, 1505000, 4}});
  EXPECT_EQ(lost.stats().dropped_frames, 297u);
  EXPECT_EQ(lost.stats().sequence_jumps, 0u);
}

// A device restarted behind a port that stayed open: its sequence and clock start at 0 again. The
// first frame is refused, the second agrees with it and starts the stream afresh.
TEST(WireProtocol, ADeviceRestartedBehindAnOpenPortStartsAfresh) {
  std::vector<Sent> sent;
  for (int k = 0; k < 50; ++k) sent.push_back({static_cast<std::uint16_t>(1000 + k), 9'000'000u + 5000u * k, 4});
  for (int k = 0; k < 50; ++k) sent.push_back({static_cast<std::uint16_t>(k), 5000u * k, 4});
  FrameDecoder d;
  const auto frames = decodeSent(d, sent);
  ASSERT_EQ(frames.size(), 99u);
  EXPECT_EQ(d.stats().time_backwards, 1u);
  EXPECT_EQ(d.stats().clock_restarts, 1u);
  EXPECT_TRUE(frames[50].clock_restarted);
  EXPECT_EQ(frames[50].sequence, 1);
  EXPECT_EQ(d.stats().dropped_frames, 0u);
}
