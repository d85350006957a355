// Recordings: round trip, a crash at every byte of the last record, damaged records skipped, bad headers,
// and the recorder end to end over TCP on loopback and over a pseudo-terminal.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "flexnav_frame.h"
#include "flexnav_text_line.h"
#include "io/live/stream_recorder.h"
#include "io/recording/recording.h"
#include "io/recording/recording_timing.h"
#include "io/transport/pseudo_terminal.h"
#include "tests/error_text.h"
#include "tests/loopback_server.h"

using namespace flexnav;
using flexnav::testing::errorOf;

namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("flexnav_rec_" + std::to_string(::getpid()) + "_" + name)).string();
}

DecodedFrame makeFrame(std::uint16_t sequence, int sensors) {
  DecodedFrame f;
  f.sequence = sequence;
  f.timestamp_us = 5000u * sequence;
  for (int s = 0; s < sensors; ++s) {
    std::array<std::int16_t, 9> axes{};
    for (int a = 0; a < 9; ++a) axes[a] = static_cast<std::int16_t>(1000 * s + 10 * a + sequence - 4000);
    f.sensors.push_back(axes);
  }
  return f;
}

RecordingHeader makeHeader(int sensors) {
  RecordingHeader h;
  h.sensors = sensors;
  h.device = "/dev/pts/9";
  h.started_utc = "2024-01-02T03:04:05Z";
  h.wire_format = "text";
  h.instrument_json = R"({"name":"x","length_mm":100})";
  h.calibration_json = R"({"sensors":[]})";
  h.shapes_to_model = NamedTransform{"InstrumentToModel", Eigen::Matrix4d::Identity()};
  h.shapes_to_model->matrix(0, 3) = 5.0;
  return h;
}

std::vector<DecodedFrame> readAll(RecordingReader& reader) {
  std::vector<DecodedFrame> frames;
  DecodedFrame f;
  while (reader.nextFrame(f)) frames.push_back(f);
  return frames;
}

std::vector<char> fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<char>& bytes, std::size_t length) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(length));
}

// A recording of its header only, `json` as an earlier FlexNav (or another writer) wrote it.
void writeHeaderOnly(const std::string& path, const std::string& json, std::uint16_t version) {
  std::vector<std::uint8_t> bytes = {'F', 'L', 'E', 'X', 'N', 'R', 'E', 'C', static_cast<std::uint8_t>(version), 0, 0, 0};
  for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<std::uint8_t>(json.size() >> (8 * k)));
  bytes.insert(bytes.end(), json.begin(), json.end());
  const std::uint32_t crc = crc32(bytes.data(), bytes.size());
  for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<std::uint8_t>(crc >> (8 * k)));
  writeBytes(path, std::vector<char>(bytes.begin(), bytes.end()), bytes.size());
}

// Writes `count` frames; returns the file size before the last frame's record.
// The bytes of a recording with the header only (a writer closed without frames or errors).
std::size_t headerOnlyBytes(int sensors) {
  const std::string path = tempPath("header_only.rec");
  { RecordingWriter writer(path, makeHeader(sensors)); }
  return std::filesystem::file_size(path);
}

std::size_t writeFrames(const std::string& path, int count, int sensors) {
  RecordingWriter writer(path, makeHeader(sensors));
  for (int i = 0; i + 1 < count; ++i) writer.addFrame(makeFrame(static_cast<std::uint16_t>(i), sensors), 100 + i);
  writer.flush();
  // Until it holds a frame the recording is not at `path` yet.
  const std::size_t before_last = count > 1 ? std::filesystem::file_size(path) : headerOnlyBytes(sensors);
  writer.addFrame(makeFrame(static_cast<std::uint16_t>(count - 1), sensors), 100 + count - 1);
  writer.flush();
  return before_last;
}

}  // namespace

TEST(Recording, RoundTrip) {
  const std::string path = tempPath("roundtrip.rec");
  {
    RecordingWriter writer(path, makeHeader(3));
    writer.addFrame(makeFrame(0, 3), 111);
    writer.addFrame(makeFrame(1, 3), 222);
    DecoderStats live;
    live.crc_errors = 4;
    live.resyncs = 5;
    live.bytes_skipped = 600;
    live.long_lines = 7;
    live.malformed_lines = 8;
    writer.addStats(live);
    writer.addFrame(makeFrame(3, 3), 333);  // sequence 2 lost
  }
  RecordingReader reader(path);
  EXPECT_EQ(reader.header().sensors, 3);
  EXPECT_EQ(reader.header().device, "/dev/pts/9");
  EXPECT_EQ(reader.header().started_utc, "2024-01-02T03:04:05Z");
  EXPECT_EQ(reader.header().instrument_json, R"({"length_mm":100,"name":"x"})");  // stored as JSON
  EXPECT_EQ(reader.header().calibration_json, R"({"sensors":[]})");
  EXPECT_EQ(reader.header().wire_format, "text");
  ASSERT_TRUE(reader.header().shapes_to_model);
  EXPECT_EQ(reader.header().shapes_to_model->name, "InstrumentToModel");
  EXPECT_EQ(reader.header().shapes_to_model->matrix, makeHeader(3).shapes_to_model->matrix);
  DecodedFrame f;
  std::uint64_t received = 0;
  ASSERT_TRUE(reader.nextFrame(f, &received));
  EXPECT_EQ(received, 111u);
  const DecodedFrame expected = makeFrame(0, 3);
  EXPECT_EQ(f.sequence, 0);
  EXPECT_EQ(f.sensors, expected.sensors);
  ASSERT_TRUE(reader.nextFrame(f, &received));
  ASSERT_TRUE(reader.nextFrame(f, &received));
  EXPECT_EQ(received, 333u);
  EXPECT_EQ(f.sequence, 3);
  EXPECT_EQ(f.timestamp_us, 15000u);
  EXPECT_EQ(f.sensors, makeFrame(3, 3).sensors);
  EXPECT_FALSE(reader.nextFrame(f));
  EXPECT_EQ(reader.tail(), RecordingTail::kComplete);
  EXPECT_EQ(reader.tailOffset(), reader.fileBytes());
  EXPECT_EQ(reader.storedStats().frames, 3u);
  EXPECT_EQ(reader.storedStats().dropped_frames, 1u);  // recounted from the sequence numbers
  EXPECT_EQ(reader.liveStats().crc_errors, 4u);
  EXPECT_EQ(reader.liveStats().resyncs, 5u);
  EXPECT_EQ(reader.liveStats().bytes_skipped, 600u);
  EXPECT_EQ(reader.liveStats().long_lines, 7u);
  EXPECT_EQ(reader.liveStats().malformed_lines, 8u);
  std::filesystem::remove(path);
}

TEST(RecordingTiming, RateAndDurationOverSegmentsCountTheLostFramesAndNotTheClocksRestart) {
  const std::string path = tempPath("timing.rec");
  {
    RecordingWriter writer(path, makeHeader(2));
    for (std::uint16_t i = 0; i < 200; ++i)  // 1 s at 200 Hz, frame 100 lost
      if (i != 100) writer.addFrame(makeFrame(i, 2), 1'000'000 + 5000u * i);
    writer.addRestart();  // the device opened again: its clock starts at 0
    for (std::uint16_t i = 0; i < 100; ++i) writer.addFrame(makeFrame(i, 2), 3'000'000 + 5000u * i);
  }
  RecordingReader reader(path);
  const RecordingTiming timing = readRecordingTiming(reader);
  EXPECT_EQ(timing.segments, 2);
  EXPECT_NEAR(timing.span_s, 0.995 + 0.495, 1e-9);
  EXPECT_EQ(reader.storedStats().frames, 299u);
  EXPECT_EQ(reader.storedStats().dropped_frames, 1u);
  EXPECT_NEAR(timing.rate_hz, 200.0, 1e-9);     // 298 intervals in 1.49 s
  EXPECT_NEAR(timing.duration_s, 1.5, 1e-9);    // and one interval a segment
  std::filesystem::remove(path);

  { RecordingWriter writer(path, makeHeader(2)); writer.addFrame(makeFrame(0, 2), 1); }
  RecordingReader one(path);
  const RecordingTiming single = readRecordingTiming(one);
  EXPECT_EQ(single.segments, 1);
  EXPECT_EQ(single.rate_hz, 0.0);  // one frame: no span, no rate
  EXPECT_EQ(single.duration_s, 0.0);
  std::filesystem::remove(path);
}

TEST(Recording, CutAtEveryByteOfTheLastRecordStillOpens) {
  const std::string path = tempPath("whole.rec"), cut = tempPath("cut.rec");
  const std::size_t before_last = writeFrames(path, 5, 4);
  const std::vector<char> bytes = fileBytes(path);
  ASSERT_EQ(bytes.size() - before_last, 8 + 8 + FLEXNAV_FRAME_BYTES(4) + 4);  // record head, time, frame, CRC
  for (std::size_t length = before_last; length < bytes.size(); ++length) {
    writeBytes(cut, bytes, length);
    RecordingReader reader(cut);
    const auto frames = readAll(reader);
    ASSERT_EQ(frames.size(), 4u) << "cut at " << length;
    EXPECT_EQ(frames.back().sequence, 3);
    EXPECT_EQ(reader.tail(), length == before_last ? RecordingTail::kComplete : RecordingTail::kTruncated);
    EXPECT_EQ(reader.tailOffset(), before_last);
  }
  std::filesystem::remove(path);
  std::filesystem::remove(cut);
}

// One flipped bit in a record once silently ended `replay` at 8 % of the frames: the reader now
// passes over the bad record and reads every sound one after it.
TEST(Recording, ADamagedRecordIsSkippedToTheNextSoundOne) {
  const std::string path = tempPath("damaged.rec");
  const std::size_t before_second = writeFrames(path, 2, 2);
  const std::size_t record_bytes = fileBytes(path).size() - before_second;
  writeFrames(path, 6, 2);
  for (const std::size_t at : {std::size_t{30}, std::size_t{5}, std::size_t{0}}) {  // sample, length, type
    std::vector<char> bytes = fileBytes(path);
    bytes[before_second + at] ^= 0x40;
    const std::string damaged = tempPath("damaged_copy.rec");
    writeBytes(damaged, bytes, bytes.size());
    RecordingReader reader(damaged);
    const auto frames = readAll(reader);
    ASSERT_EQ(frames.size(), 5u) << "byte " << at;
    EXPECT_EQ(frames[1].sequence, 2);
    EXPECT_EQ(reader.storedStats().dropped_frames, 1u);  // the skipped frame is a sequence gap
    EXPECT_EQ(reader.tail(), RecordingTail::kComplete);
    EXPECT_EQ(reader.damage().spans, 1);
    EXPECT_EQ(reader.damage().bytes, record_bytes);
    EXPECT_EQ(reader.damage().first_offset, before_second);
    std::filesystem::remove(damaged);
  }
  std::filesystem::remove(path);
}

TEST(Recording, GarbageBetweenAndAfterRecordsIsReportedAsDamage) {
  const std::string path = tempPath("garbage.rec");
  const std::size_t before_second = writeFrames(path, 2, 2);
  writeFrames(path, 4, 2);
  std::vector<char> bytes = fileBytes(path);
  const std::vector<char> garbage = {1, 0, 0, 0, 9, 0, 0, 0, 'n', 'o', 't', ' ', 'a', ' ', 'r', 'e', 'c', 'o', 'r', 'd'};
  bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(before_second), garbage.begin(), garbage.end());
  const std::string trailing = "trailing bytes, no record";
  bytes.insert(bytes.end(), trailing.begin(), trailing.end());
  writeBytes(path, bytes, bytes.size());
  RecordingReader reader(path);
  EXPECT_EQ(readAll(reader).size(), 4u);
  EXPECT_EQ(reader.damage().spans, 1);
  EXPECT_EQ(reader.damage().bytes, garbage.size());
  EXPECT_EQ(reader.tail(), RecordingTail::kDamaged);  // the trailing garbage holds no record
  EXPECT_EQ(reader.fileBytes() - reader.tailOffset(), trailing.size());
  std::filesystem::remove(path);
}

// A recording an older recorder made of a device that lied: the reader refuses the stored frames
// of another sensor count or stamped back, counts them, and calls none of it damage.
TEST(Recording, StoredFramesThatLieAreRefusedAndCountedNotDamage) {
  const std::string path = tempPath("lies.fnrec");
  {
    RecordingWriter writer(path, makeHeader(4));
    for (int k = 0; k < 20; ++k) {
      DecodedFrame f = makeFrame(static_cast<std::uint16_t>(k), k == 5 ? 33 : 4);
      if (k == 9) f.timestamp_us = 0;  // stamped back to the start
      writer.addFrame(f, 1'700'000'000'000'000ull + 5000ull * k);
    }
    writer.flush();
  }
  RecordingReader reader(path);
  const std::vector<DecodedFrame> frames = readAll(reader);
  EXPECT_EQ(frames.size(), 18u);
  for (const DecodedFrame& f : frames) EXPECT_EQ(f.sensors.size(), 4u);
  EXPECT_EQ(reader.storedStats().wrong_sensors, 1u);
  EXPECT_EQ(reader.storedStats().time_backwards, 1u);
  EXPECT_EQ(reader.damage().spans, 0);
  EXPECT_EQ(reader.tail(), RecordingTail::kComplete);
  std::filesystem::remove(path);
}

TEST(Recording, AnExistingFileIsReplacedOnlyOnceTheNewRecordingHoldsAFrame) {
  // `record` on a full disk once truncated a good recording at its first frame.
  const std::string path = tempPath("keep.rec");
  writeFrames(path, 10, 2);
  const std::vector<char> good = fileBytes(path);
  {
    RecordingWriter writer(path, makeHeader(2));
    writer.flush();  // nothing queued: the old file is still there, whole
    EXPECT_EQ(fileBytes(path), good);
    writer.addFrame(makeFrame(0, 2), 100);
    writer.flush();  // the first frame: now the new recording takes the old one's place
    EXPECT_NE(fileBytes(path), good);
  }
  RecordingReader reader(path);
  DecodedFrame frame;
  int frames = 0;
  while (reader.nextFrame(frame)) ++frames;
  EXPECT_EQ(frames, 1);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())));
}

// Every write that grows a file fails with EFBIG from here on (SIGXFSZ ignored), as on a full disk.
static void noFileGrowth() {
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit none{};
  ::setrlimit(RLIMIT_FSIZE, &none);
}

TEST(Recording, AFullDiskAtTheHeaderLeavesNoEmptyTemporary) {
  // `record --replace` on a full disk once left a 0-byte NAME.tmp.PID beside the old recording.
  // A file size limit of 0 makes the header's write fail as a full disk does (EFBIG for ENOSPC).
  const std::string path = tempPath("full.rec");
  writeFrames(path, 10, 2);
  const std::vector<char> good = fileBytes(path);
  EXPECT_EXIT(
      {
        noFileGrowth();
        try {
          RecordingWriter writer(path, makeHeader(2));
        } catch (const std::runtime_error&) {
          std::exit(std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())) ? 1 : 42);
        }
        std::exit(2);
      },
      ::testing::ExitedWithCode(42), "");
  EXPECT_EQ(fileBytes(path), good);
  std::filesystem::remove(path);
}

TEST(Recording, AStoredRegistrationWithoutANameIsNamedForItsShapes) {
  const std::string path = tempPath("unnamed.rec");
  // As `record --transform` stored a `register` file before: no name, the registration's figures beside the matrix.
  const std::string registration = R"({"mode":"rigid","fre_rms_mm":0.2,"matrix":[[0,-1,0,7],[1,0,0,0],[0,0,1,0],[0,0,0,1]]})";
  writeHeaderOnly(path, R"({"sensors":2,"device":"/dev/pts/3","instrument_to_model":)" + registration + "}", 1);
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected.topRows<2>() << 0, -1, 0, 7, 1, 0, 0, 0;
  {
    const RecordingReader reader(path);
    ASSERT_TRUE(reader.header().shapes_to_model);
    EXPECT_EQ(reader.header().shapes_to_model->name, "InstrumentToModel");
    EXPECT_EQ(reader.header().shapes_to_model->matrix, expected);
  }
  writeHeaderOnly(path, R"({"sensors":2,"base":"127.0.0.1:18944:BaseToTracker","instrument_to_model":)" + registration + "}", 2);
  EXPECT_EQ(RecordingReader(path).header().shapes_to_model->name, "TrackerToModel");  // its shapes are on the tracked base
  writeHeaderOnly(path, R"({"sensors":2,"instrument_to_model":{"name":"ModelToTracker","matrix":[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}})", 1);
  EXPECT_EQ(RecordingReader(path).header().shapes_to_model->name, "ModelToTracker");  // a name of its own is kept
  writeHeaderOnly(path, R"({"sensors":2,"instrument_to_model":null})", 1);
  EXPECT_FALSE(RecordingReader(path).header().shapes_to_model);
  writeHeaderOnly(path, R"({"sensors":2,"instrument_to_model":{"matrix":"I"}})", 1);
  EXPECT_NE(errorOf([&] { RecordingReader r(path); }).find("damaged recording header (its instrument_to_model: 'matrix' must be 4 rows of 4)"),
            std::string::npos);
  std::filesystem::remove(path);
}

TEST(Recording, BadHeadersFailWithOneClearError) {
  const std::string path = tempPath("bad.rec");
  writeFrames(path, 1, 1);
  std::vector<char> bytes = fileBytes(path);

  EXPECT_NE(errorOf([&] { RecordingReader r(tempPath("missing.rec")); }).find("cannot open"), std::string::npos);

  writeBytes(path, std::vector<char>{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '!', '!', '!', '!', '!', '!'}, 17);
  EXPECT_NE(errorOf([&] { RecordingReader r(path); }).find("not a FlexNav recording"), std::string::npos);

  std::vector<char> v2 = bytes;  // a version from the future
  v2[8] = 3;
  writeBytes(path, v2, v2.size());
  EXPECT_NE(errorOf([&] { RecordingReader r(path); }).find("format version 3 is not supported"), std::string::npos);

  for (std::size_t length : {std::size_t{4}, std::size_t{12}, std::size_t{20}}) {
    writeBytes(path, bytes, length);
    const std::string error = errorOf([&] { RecordingReader r(path); });
    EXPECT_TRUE(error.find("truncated recording header") != std::string::npos ||
                (length < 8 && error.find("not a FlexNav recording") != std::string::npos)) << error;
  }

  std::vector<char> damaged = bytes;
  damaged[20] ^= 1;  // inside the header JSON
  writeBytes(path, damaged, damaged.size());
  EXPECT_NE(errorOf([&] { RecordingReader r(path); }).find("damaged recording header"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(StreamRecorder, OverTcpOnLoopback) {
  const flexnav::testing::LoopbackServer server;
  std::thread device([&server] {
    const int client = server.acceptClient();
    std::vector<std::int16_t> samples(2 * 9, 7);
    std::uint8_t frame[FLEXNAV_MAX_FRAME_BYTES];
    for (std::uint16_t i = 0; i < 50; ++i) {
      if (i == 20) continue;  // lost
      const std::size_t n = flexnav_encode_frame(frame, sizeof frame, i, 1000u * i, 2, samples.data());
      if (i == 30) frame[20] ^= 0xFF;  // CRC fails
      ::send(client, frame, n, 0);
    }
    ::send(client, "garbage", 7, 0);
    ::close(client);
  });
  StreamRecordingOptions options;
  options.session.device = server.address();
  options.out_path = tempPath("tcp.rec");
  options.seconds = 10.0;
  std::atomic<bool> stop{false};
  const StreamRecordingSummary summary = recordStream(options, stop);
  device.join();
  EXPECT_TRUE(summary.device_ended);
  EXPECT_EQ(summary.stats.frames, 48u);
  EXPECT_EQ(summary.stats.crc_errors, 1u);
  RecordingReader reader(options.out_path);
  EXPECT_EQ(readAll(reader).size(), 48u);
  EXPECT_EQ(reader.header().sensors, 2);
  EXPECT_EQ(reader.storedStats().dropped_frames, 2u);  // the lost frame and the corrupted one
  EXPECT_EQ(reader.liveStats().crc_errors, 1u);
  EXPECT_EQ(reader.tail(), RecordingTail::kComplete);
  std::filesystem::remove(options.out_path);
}

TEST(StreamRecorder, TextLinesOverTcpAreStoredAsTheirFrames) {
  const flexnav::testing::LoopbackServer server;
  std::vector<std::int16_t> samples(2 * 9);
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = static_cast<std::int16_t>(i % 2 ? -32768 + 11 * i : 32767 - 13 * i);
  std::thread device([&server, &samples] {
    const int client = server.acceptClient();
    ::send(client, "boot\r\n", 6, 0);
    char line[FLEXNAV_TEXT_LINE_BYTES(2) + 1];
    for (std::uint16_t i = 0; i < 50; ++i) {
      if (i == 20) continue;  // lost
      const std::size_t n = flexnav_encode_text_line(line, sizeof line, i, 1000u * i, 2, samples.data());
      if (i == 30) line[n - 4] = line[n - 4] == '0' ? '1' : '0';  // checksum fails
      ::send(client, line, n, 0);
    }
    ::close(client);
  });
  StreamRecordingOptions options;
  options.session.device = server.address();
  options.out_path = tempPath("tcp_text.rec");
  options.seconds = 10.0;  // and --format auto
  std::atomic<bool> stop{false};
  const StreamRecordingSummary summary = recordStream(options, stop);
  device.join();
  EXPECT_EQ(summary.format, WireFormat::kText);
  EXPECT_EQ(summary.stats.frames, 48u);
  EXPECT_EQ(summary.stats.crc_errors, 1u);
  char bad[FLEXNAV_TEXT_LINE_BYTES(2) + 1];
  const std::size_t bad_bytes = flexnav_encode_text_line(bad, sizeof bad, 30, 30000u, 2, samples.data());
  EXPECT_EQ(summary.stats.bytes_skipped, 6u + bad_bytes);  // "boot\r\n" and the bad line
  RecordingReader reader(options.out_path);
  EXPECT_EQ(reader.header().wire_format, "text");
  const auto frames = readAll(reader);
  ASSERT_EQ(frames.size(), 48u);
  EXPECT_EQ(frames[47].sequence, 49);
  EXPECT_EQ(frames[47].timestamp_us, 49000u);
  for (size_t a = 0; a < 9; ++a) EXPECT_EQ(frames[47].sensors[1][a], samples[9 + a]);
  EXPECT_EQ(reader.storedStats().dropped_frames, 2u);
  EXPECT_EQ(reader.liveStats().crc_errors, 1u);
  std::filesystem::remove(options.out_path);
}

TEST(StreamRecorder, BadDevicesWriteNothing) {
  std::atomic<bool> stop{false};
  StreamRecordingOptions options;
  options.out_path = tempPath("never.rec");
  for (const std::string device : {"/dev/nonexistent-tty", "udp://127.0.0.1:9", "tcp://127.0.0.1:1", "/dev/null?baud=12"}) {
    options.session.device = device;
    const std::string error = errorOf([&] { recordStream(options, stop); });
    EXPECT_EQ(error.rfind(device + ": ", 0), 0u) << error;
    EXPECT_FALSE(std::filesystem::exists(options.out_path));
  }
  EXPECT_NE(errorOf([&] { options.session.device = "udp://x:1"; recordStream(options, stop); }).find("unknown scheme 'udp'"), std::string::npos);
  options.session.device = "/dev/null";  // opens, ends at once, no frame
  EXPECT_NE(errorOf([&] { recordStream(options, stop); }).find("no intact frame"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(options.out_path));
}

TEST(PseudoTerminal, NoticesItsReaderAndHangsUp) {
  PseudoTerminal pty;
  EXPECT_FALSE(pty.waitForReader(0.05));
  StreamRecordingOptions options;
  options.session.device = pty.devicePath();
  options.out_path = tempPath("pty.rec");
  options.seconds = 10.0;
  std::atomic<bool> stop{false};
  StreamRecordingSummary summary;
  std::thread recorder([&] { summary = recordStream(options, stop); });
  ASSERT_TRUE(pty.waitForReader(5.0));
  std::vector<std::int16_t> samples(64 * 9, -3);
  std::uint8_t frame[FLEXNAV_MAX_FRAME_BYTES];
  for (std::uint16_t i = 0; i < 200; ++i) {  // 233 kB: more than the pty buffers, so the reader must keep up
    const std::size_t n = flexnav_encode_frame(frame, sizeof frame, i, 1000u * i, 64, samples.data());
    ASSERT_EQ(pty.write(frame, n, 5.0), n);
  }
  pty.drain(5.0);
  pty.hangUp();
  recorder.join();
  EXPECT_TRUE(summary.device_ended);
  EXPECT_LT(summary.elapsed_s, 5.0);
  EXPECT_EQ(summary.stats.frames, 200u);
  std::filesystem::remove(options.out_path);
}
