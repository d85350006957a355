// The replay: transport: a recording played back as a device, through DeviceStream and the
// recorder (a copy of the sample recording), paced as recorded or as fast as possible; a restart
// marker ends it; bad addresses fail with "ADDRESS: reason".
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "io/live/device_stream.h"
#include "io/live/stream_processor.h"
#include "io/live/stream_recorder.h"
#include "io/recording/recording.h"
#include "io/transport/byte_source.h"
#include "tests/error_text.h"

using namespace flexnav;
using flexnav::testing::errorOf;

namespace {

const std::string kSample = std::string(FLEXNAV_SOURCE_DIR) + "/resources/recordings/virtual_colonoscope_1.5s.fnrec";

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("flexnav_replay_" + std::to_string(::getpid()) + "_" + name)).string();
}

struct Stored {
  std::vector<DecodedFrame> frames;
  std::vector<std::uint64_t> received_unix_us;
  std::vector<std::uint8_t> wire;  // every frame's wire bytes, in order
  int segments = 1;
};

Stored readStored(const std::string& path) {
  RecordingReader reader(path);
  Stored out;
  DecodedFrame frame;
  std::uint64_t received = 0;
  std::vector<std::uint8_t> wire;
  while (reader.nextFrame(frame, &received, &wire)) {
    out.frames.push_back(frame);
    out.received_unix_us.push_back(received);
    out.wire.insert(out.wire.end(), wire.begin(), wire.end());
  }
  out.segments = reader.segment() + 1;
  return out;
}

void expectSameFrames(const std::vector<DecodedFrame>& a, const std::vector<DecodedFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].sequence, b[i].sequence) << i;
    EXPECT_EQ(a[i].timestamp_us, b[i].timestamp_us) << i;
    EXPECT_EQ(a[i].sensors, b[i].sensors) << i;
  }
}

struct Copy {
  StreamRecordingSummary summary;
  double seconds = 0.0;
};

Copy copyThroughRecorder(const std::string& address, const std::string& out_path) {
  std::atomic<bool> stop{false};
  StreamRecordingOptions options;
  options.session.device = address;
  options.out_path = out_path;
  const auto start = std::chrono::steady_clock::now();
  Copy copy;
  copy.summary = recordStream(options, stop);
  copy.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return copy;
}

}  // namespace

TEST(ReplaySource, YieldsTheStoredWireBytesInOrderThenEnds) {
  const Stored stored = readStored(kSample);
  ASSERT_EQ(stored.frames.size(), 150u);
  auto source = streamDevices().open("replay:" + kSample + "?speed=0");
  std::vector<std::uint8_t> bytes, chunk(1000);  // smaller than two frames: frames split across reads
  for (int reads = 0; reads < 100000; ++reads) {
    const ByteRead got = source->read(chunk.data(), chunk.size(), 1.0);
    bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(got.bytes));
    if (got.ended) break;
  }
  EXPECT_EQ(bytes, stored.wire);
  EXPECT_TRUE(source->read(chunk.data(), chunk.size(), 0.1).ended);  // stays ended
}

TEST(ReplaySource, DeviceStreamDecodesEveryFrame) {
  const Stored stored = readStored(kSample);
  DeviceStream stream("replay:" + kSample + "?speed=0", false);
  std::vector<DecodedFrame> frames;
  for (int reads = 0; reads < 10000; ++reads) {
    ReceivedFrames got = stream.read(1.0, [] { return 10.0; });
    frames.insert(frames.end(), got.frames.begin(), got.frames.end());
    if (got.ended) break;
  }
  expectSameFrames(frames, stored.frames);
  EXPECT_EQ(stream.stats().frames, 150u);
  EXPECT_EQ(stream.stats().crc_errors, 0u);
  EXPECT_EQ(stream.stats().dropped_frames, 0u);
  EXPECT_EQ(stream.format(), WireFormat::kBinary);
}

TEST(ReplaySource, AsFastAsPossibleCopiesTheSampleRecording) {
  const Stored stored = readStored(kSample);
  const double span_s = (stored.received_unix_us.back() - stored.received_unix_us.front()) * 1e-6;
  ASSERT_GT(span_s, 1.4);
  const std::string out = tempPath("fast.fnrec");
  const Copy copy = copyThroughRecorder("replay:" + kSample + "?speed=0", out);
  EXPECT_EQ(copy.summary.stats.frames, 150u);
  EXPECT_EQ(copy.summary.stats.crc_errors, 0u);
  EXPECT_EQ(copy.summary.stats.dropped_frames, 0u);
  EXPECT_TRUE(copy.summary.device_ended);
  EXPECT_LT(copy.seconds, 0.5 * span_s) << "speed 0 took " << copy.seconds << " s";
  const Stored copied = readStored(out);
  expectSameFrames(copied.frames, stored.frames);
  EXPECT_EQ(copied.wire, stored.wire);
  EXPECT_EQ(RecordingReader(out).header().sensors, 32);
  std::filesystem::remove(out);
}

TEST(ReplaySource, RealTimeTakesTheRecordingsDuration) {
  const Stored stored = readStored(kSample);
  const double span_s = (stored.received_unix_us.back() - stored.received_unix_us.front()) * 1e-6;
  const std::string out = tempPath("real.fnrec");
  const Copy copy = copyThroughRecorder("replay:" + kSample, out);  // speed 1 is the default
  EXPECT_EQ(copy.summary.stats.frames, 150u);
  EXPECT_GE(copy.seconds, 0.9 * span_s);
  EXPECT_LT(copy.seconds, span_s + 10.0);  // generous: a loaded build machine
  expectSameFrames(readStored(out).frames, stored.frames);
  // The copy's receive times keep the recording's pacing: the same span, give or take scheduling.
  const Stored copied = readStored(out);
  const double copied_span_s = (copied.received_unix_us.back() - copied.received_unix_us.front()) * 1e-6;
  EXPECT_GE(copied_span_s, 0.9 * span_s);
  std::filesystem::remove(out);
}

TEST(ReplaySource, FeedsTheLiveProcessingThread) {
  StreamProcessorSettings settings;
  settings.device = "replay:" + kSample + "?speed=4";  // 0.37 s
  settings.setup = readChainShapeSetup(std::string(FLEXNAV_SOURCE_DIR) + "/resources/instruments/demo_colonoscope.json", "");
  settings.setup.settings.cradle_s = 0.0;
  settings.setup.settings.every_s = 0.0;  // a shape for every newest frame, the last one included
  settings.reconnect = false;
  StreamProcessor processor(settings);
  std::optional<LiveState> last;
  for (int i = 0; i < 400 && processor.counts().running; ++i)
    if (auto state = processor.takeNewest(0.05)) last = state;
  if (auto state = processor.takeNewest(0.0)) last = state;
  const StreamProcessorCounts counts = processor.counts();
  EXPECT_FALSE(counts.running);  // the replay ended, and without reconnect so did the thread
  EXPECT_EQ(counts.error, "");
  EXPECT_EQ(counts.stats.frames, 150u);
  EXPECT_GT(counts.shapes, 0u);
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->sequence, readStored(kSample).frames.back().sequence);
}

TEST(ReplaySource, ARestartMarkerEndsTheStream) {
  const std::string path = tempPath("segments.fnrec");
  {
    RecordingHeader header;
    header.sensors = 2;
    header.device = "/dev/pts/9";
    RecordingWriter writer(path, header);
    for (std::uint16_t i = 0; i < 5; ++i) {
      if (i == 3) writer.addRestart();
      DecodedFrame f;
      f.sequence = static_cast<std::uint16_t>(i < 3 ? 100 + i : i);
      f.timestamp_us = 1000u * f.sequence;
      f.sensors.assign(2, std::array<std::int16_t, 9>{1, 2, 3, 4, 5, 6, 7, 8, static_cast<std::int16_t>(i)});
      writer.addFrame(f, 1'000'000u + 10'000u * i);
    }
  }
  ASSERT_EQ(readStored(path).segments, 2);
  const std::string out = tempPath("segments_copy.fnrec");
  const Copy copy = copyThroughRecorder("replay:" + path + "?speed=0", out);
  EXPECT_EQ(copy.summary.stats.frames, 3u);
  const Stored copied = readStored(out);
  ASSERT_EQ(copied.frames.size(), 3u);
  EXPECT_EQ(copied.frames.back().sequence, 102);
  EXPECT_EQ(copied.segments, 1);
  std::filesystem::remove(path);
  std::filesystem::remove(out);
}

TEST(ReplaySource, BadAddressesFailWithTheAddressAndAReason) {
  const std::string text = tempPath("notes.txt");
  std::ofstream(text) << "not a recording, just text\n";
  const std::string none = tempPath("none.fnrec");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"replay:" + none, "cannot open recording"},
      {"replay:" + text, "not a FlexNav recording"},
      {"replay:", "expected replay:PATH"},
      {"replay:" + kSample + "?speed=-1", "bad speed '-1'"},
      {"replay:" + kSample + "?speed=fast", "bad speed 'fast'"},
      {"replay:" + kSample + "?speed=", "bad speed ''"},
      {"replay:" + kSample + "?speed=2x", "bad speed '2x'"},
      {"replay:" + kSample + "?speed=nan", "bad speed 'nan'"},
  };
  for (const auto& [address, reason] : cases) {
    const std::string error = errorOf<std::runtime_error>([&] { streamDevices().open(address); });
    EXPECT_EQ(error.rfind(address + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(reason), std::string::npos) << error;
    EXPECT_EQ(error.find(address + ": " + address.substr(7) + ": "), std::string::npos) << "path said twice: " << error;
  }
  // Through the recorder: the same error, nothing written.
  const std::string out = tempPath("never.fnrec");
  EXPECT_NE(errorOf([&] { copyThroughRecorder("replay:" + text, out); }).find("not a FlexNav recording"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  // Other speeds parse.
  EXPECT_NO_THROW(streamDevices().open("replay:" + kSample + "?speed=2.5"));
  EXPECT_NO_THROW(streamDevices().open("replay:" + kSample + "?speed=1"));
  std::filesystem::remove(text);
}
