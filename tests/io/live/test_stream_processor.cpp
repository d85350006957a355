// The live half of the device stream: the bounded queue, frames to shapes (live and from a
// recording), the processing thread over a real pseudo-terminal fed by the virtual device, bad
// inputs, and a device closed and reopened 20 times mid-stream while a recording runs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/sim/raw_chain_generator.h"
#include "io/sim/virtual_device.h"
#include "io/files/input_paths.h"
#include "io/files/instrument_json.h"
#include "io/live/bounded_queue.h"
#include "io/live/frame_shape_tracker.h"
#include "io/offline/recording_shapes.h"
#include "io/live/stream_health.h"
#include "io/live/stream_processor.h"
#include "io/recording/recording.h"
#include "tests/error_text.h"
#include "tests/io/live/live_chain.h"

using namespace flexnav;
using flexnav::testing::errorOf;
using namespace flexnav::testing;

namespace {

// The processor on `device` with the live setup (tests/io/live/live_chain.h).
StreamProcessorSettings liveSettings(const std::string& device) {
  StreamProcessorSettings settings;
  settings.device = device;
  settings.setup = liveSetup();
  return settings;
}

VirtualDeviceSettings virtualDevice(const std::string& link, double seconds, int sensors = 32) {
  VirtualDeviceSettings s;
  s.sensors = sensors;
  s.rate_hz = 200.0;
  s.seconds = seconds;
  s.link_path = link;
  s.wait_reader_s = 10.0;
  s.mems = MemsSpec::idealQuantised();
  return s;
}

// Waits until the processor has decoded `frames` frames or stopped; false after `seconds`.
bool waitForFrames(const StreamProcessor& processor, std::uint64_t frames, double seconds) {
  for (int i = 0; i < seconds * 100; ++i) {
    const StreamProcessorCounts c = processor.counts();
    if (c.stats.frames >= frames || !c.running) return c.stats.frames >= frames;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST(BoundedQueue, DropsTheOldestWhenFullAndHandsOutTheNewest) {
  BoundedQueue<int> queue(4);
  for (int i = 0; i < 10; ++i) queue.push(i);
  EXPECT_EQ(queue.dropped(), 6u);  // 0..5 pushed out
  const std::optional<int> newest = queue.takeNewest(0.0);
  ASSERT_TRUE(newest);
  EXPECT_EQ(*newest, 9);
  EXPECT_EQ(queue.dropped(), 9u);  // 6, 7, 8 passed over
  EXPECT_FALSE(queue.takeNewest(0.01));
  EXPECT_NE(errorOf<std::invalid_argument>([] { BoundedQueue<int> none(0); }), "");
}

TEST(FrameShapeTracker, OneShapePerFrameOrPerIntervalWithTheCentrelineSampledEvery10mm) {
  RawChainGenerator generator(32, 200.0, MemsSpec::idealQuantised(), EarthModel(), 3);
  FrameShapeTracker every_frame(liveSetup(0.0)), every_100ms(liveSetup(0.1));
  int shapes_each = 0, shapes_100ms = 0;
  std::optional<TimedShape> last;
  for (int i = 0; i < 200; ++i) {  // 1 s at 200 Hz
    const DecodedFrame frame = generatedFrame(generator, i, 200.0);
    if ((last = every_frame.push(frame, 0, false))) ++shapes_each;
    if (every_100ms.push(frame, 0, false)) ++shapes_100ms;
  }
  EXPECT_EQ(shapes_each, 200);
  EXPECT_EQ(shapes_100ms, 10);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->shape.centreline.size(), 161u);  // 0..1600 mm every 10 mm
  EXPECT_EQ(last->shape.sensor_positions_mm.size(), 32u);
  EXPECT_NEAR(last->t_s, 0.995, 1e-9);
  // The sensors rock a few degrees about the base orientation: the tip stays near the straight shaft's.
  EXPECT_GT(last->shape.centreline.back().position_mm.x(), 1590.0);
  EXPECT_LT(last->shape.centreline.back().position_mm.tail<2>().norm(), 40.0);
}

TEST(FrameShapeTracker, FramesNotWantedGetNoShapeAndTheNextWantedOneIsDue) {
  RawChainGenerator generator(32, 200.0, MemsSpec::idealQuantised(), EarthModel(), 3);
  FrameShapeTracker tracker(liveSetup(0.1));
  int shapes = 0;
  for (int i = 0; i < 200; ++i)  // only every 30th frame wanted (5 ms apart): 0, 30 .. 180
    if (tracker.push(generatedFrame(generator, i, 200.0), 0, false, false, i % 30 == 0)) ++shapes;
  EXPECT_EQ(shapes, 7);  // 150 ms apart: each wanted frame is past the next due time
}

TEST(FrameShapeTracker, TheVirtualDevicesRockingIsNoRestInTheCradle) {
  ChainShapeSetup setup = liveSetup();
  setup.settings.cradle_s = 3.0;
  FrameShapeTracker tracker(setup);
  RawChainGenerator generator(32, 200.0, MemsSpec::idealQuantised(), EarthModel(), 3);
  const std::string error = errorOf<std::runtime_error>([&] {
    for (int i = 0; i < 700; ++i) tracker.push(generatedFrame(generator, i, 200.0), 0, false);
  });
  EXPECT_NE(error.find("rested only 0.5"), std::string::npos) << error;
  EXPECT_NE(error.find("s in its cradle before moving (at least 1 s is needed"), std::string::npos) << error;
}

TEST(FrameShapeTracker, TheReadersGoOnWithoutACradleWhenTheInstrumentMovesFromTheStart) {
  // ParaView's File > Open once failed on the sample recording with the default 3 s cradle.
  ChainShapeSetup setup = liveSetup();
  setup.settings.cradle_s = 3.0;
  setup.settings.cradle_if_rested = true;
  FrameShapeTracker tracker(setup);
  RawChainGenerator generator(32, 200.0, MemsSpec::idealQuantised(), EarthModel(), 3);
  int shapes = 0;
  for (int i = 0; i < 700; ++i) shapes += tracker.push(generatedFrame(generator, i, 200.0), 0, false).has_value();
  EXPECT_EQ(shapes, 600);  // from the moment it was seen to move, 0.5 s (100 frames) in
}

TEST(FrameShapeTracker, FramesOfAnotherChainAreRefused) {
  FrameShapeTracker tracker(liveSetup());
  RawChainGenerator generator(8, 200.0, MemsSpec::icm20948(), EarthModel(), 3);
  const std::string error = errorOf<std::runtime_error>([&] { tracker.push(generatedFrame(generator, 0, 200.0), 0, false); });
  EXPECT_NE(error.find("sends 8 sensors"), std::string::npos) << error;
}

TEST(RecordingShapes, ShapesAtTheRequestedIntervalFromTheRecordingsOwnInstrument) {
  const std::string path = tempPath("shapes.fnrec");
  writeRecording(path, 400, 200.0, fileText(demoInstrumentPath()));  // 2 s
  RecordingShapeOptions options;
  options.settings.cradle_s = 0.0;
  options.settings.every_s = 0.1;
  const RecordingShapes shapes = shapesOfRecording(path, options);
  EXPECT_EQ(shapes.frames, 400u);
  ASSERT_EQ(shapes.shapes.size(), 20u);
  EXPECT_NEAR(shapes.shapes.front().t_s, 0.0, 1e-9);
  EXPECT_NEAR(shapes.shapes.back().t_s, 1.9, 1e-9);
  // Each shape knows its frame, as the live stream's do: every 20th at 200 Hz.
  ASSERT_EQ(shapes.sequences.size(), 20u);
  EXPECT_EQ(shapes.sequences.front(), 0);
  EXPECT_EQ(shapes.sequences.back(), 380);
  EXPECT_EQ(shapes.sensor_arcs_mm.size(), 32u);
  std::filesystem::remove(path);
}

TEST(RecordingShapes, BadInputsSayWhatIsWrong) {
  const std::string bare = tempPath("bare.fnrec"), text = tempPath("text.fnrec");
  writeRecording(bare, 10, 200.0, "");
  std::ofstream(text) << "not a recording";
  RecordingShapeOptions options;
  EXPECT_NE(errorOf([&] { shapesOfRecording(bare, options); }).find("has no instrument config"), std::string::npos);
  EXPECT_NE(errorOf([&] { shapesOfRecording(text, options); }).find("not a FlexNav recording"), std::string::npos);
  options.instrument_path = tempPath("missing.json");
  EXPECT_NE(errorOf([&] { shapesOfRecording(bare, options); }).find("cannot open instrument config"), std::string::npos);
  // An empty calibration file named is an error, never "no calibration".
  const std::string empty = tempPath("empty.json");
  std::ofstream(empty).close();
  options.instrument_path = demoInstrumentPath();
  options.calibration_path = empty;
  EXPECT_EQ(errorOf([&] { shapesOfRecording(bare, options); }),
            empty + ": an empty file, not a chain calibration (flexnav calibrate --chain)");
  EXPECT_EQ(errorOf([&] { readChainShapeSetup(demoInstrumentPath(), empty); }),
            empty + ": an empty file, not a chain calibration (flexnav calibrate --chain)");
  std::filesystem::remove(empty);
  std::filesystem::remove(bare);
  std::filesystem::remove(text);
}

// A chain calibration's text for the virtual device's 32 sensors: each gyroscope `bias_radps` off in x.
std::string gyroBiasCalibration(double bias_radps) {
  const nlohmann::json identity = {{"model", "full"}, {"offset", {0, 0, 0}}, {"matrix", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                                   {"reference_norm", 1.0}};
  nlohmann::json sensors = nlohmann::json::array();
  for (int id = 0; id < 32; ++id)
    sensors.push_back({{"id", id}, {"accel", identity}, {"mag", identity}, {"gyro", {{"bias", {bias_radps, 0, 0}}}}});
  return nlohmann::json{{"sensors", sensors}}.dump();
}

TEST(DeviceShapeSetup, AReplayBringsItsOwnInstrumentAndCalibrationAFileNamedOverrides) {
  const std::string path = tempPath("own.fnrec"), other = tempPath("other_calibration.json");
  RecordingHeader header = testHeader(32, fileText(demoInstrumentPath()));
  header.calibration_json = gyroBiasCalibration(0.01);
  RawChainGenerator generator(32, 200.0, MemsSpec::idealQuantised(), EarthModel(), 3);
  RecordingWriter(path, header).addFrame(generatedFrame(generator, 0, 200.0), 1'700'000'000'000'000ull);
  std::ofstream(other) << gyroBiasCalibration(0.02);
  const ChainShapeSetup own = deviceShapeSetup("replay:" + path + "?speed=0", "", "");
  EXPECT_EQ(own.instrument.sensors.size(), 32u);
  ASSERT_EQ(own.calibration.size(), 32u);
  EXPECT_DOUBLE_EQ(own.calibration.at(31).gyro_bias_radps.x(), 0.01);
  const ChainShapeSetup overridden = deviceShapeSetup("replay:" + path, "", other);
  ASSERT_EQ(overridden.calibration.size(), 32u);
  EXPECT_DOUBLE_EQ(overridden.calibration.at(31).gyro_bias_radps.x(), 0.02);
  // A device that is no recording brings nothing: the instrument must be named.
  EXPECT_EQ(errorOf([&] { deviceShapeSetup("/dev/ttyACM0", "", ""); }), "no instrument config given");
  EXPECT_NE(errorOf([&] { deviceShapeSetup("replay:" + tempPath("missing.fnrec"), "", ""); }).find("missing.fnrec"), std::string::npos);
  std::filesystem::remove(path);
  std::filesystem::remove(other);
}

// serve-igtl's STATUS from the processor's counts: ready while frames come, and why not otherwise.
TEST(StreamHealth, NotReadyFromHalfASecondWithoutAFrameOrWhenTheDeviceHungUpSayingWhy) {
  const auto now = std::chrono::steady_clock::now();
  StreamProcessorCounts c;
  c.running = c.device_open = true;
  c.stats.frames = 300;
  EXPECT_EQ(streamHealth(c, now).text, "waiting for the device's first frame; frames 300, lost 0, crc errors 0, reconnects 0");
  c.last_frame = now - std::chrono::milliseconds(400);
  EXPECT_TRUE(streamHealth(c, now).ready());
  EXPECT_EQ(streamHealth(c, now).text, "frames 300, lost 0, crc errors 0, reconnects 0");
  c.last_frame = now - std::chrono::milliseconds(600);
  EXPECT_FALSE(streamHealth(c, now).ready());
  EXPECT_EQ(streamHealth(c, now).text, "no frame for 0.6 s; frames 300, lost 0, crc errors 0, reconnects 0");
  c.device_open = false;
  c.stats.wrong_sensors = 2;
  EXPECT_EQ(streamHealth(c, now).condition, StreamCondition::kDeviceGone);
  EXPECT_EQ(streamHealth(c, now).text, "the device hung up, reopening it; frames 300, lost 0, crc errors 0, reconnects 0, refused 2");
  c.running = false;
  EXPECT_EQ(streamHealth(c, now).condition, StreamCondition::kEnded);
}

TEST(StreamHealth, ANewestShapeNotToBeTrustedLeadsTheTextOfAReadyStream) {
  const auto now = std::chrono::steady_clock::now();
  StreamProcessorCounts c;
  c.running = c.device_open = true;
  c.stats.frames = 300;
  c.last_frame = now;
  c.newest_quality = ShapeQuality{true, 2.0, 0};
  EXPECT_EQ(streamHealth(c, now).text, "frames 300, lost 0, crc errors 0, reconnects 0");
  c.newest_quality = ShapeQuality{false, 80.0, kDoubtGyroClipped};
  EXPECT_TRUE(streamHealth(c, now).ready());
  EXPECT_EQ(streamHealth(c, now).text,
            "newest shape NOT TRUSTED: tip sigma 80 mm: a gyroscope at its range's end; frames 300, lost 0, crc errors 0, "
            "reconnects 0");
}

TEST(StreamProcessor, ABadDeviceAddressFailsAtOnce) {
  StreamProcessorSettings settings = liveSettings(tempPath("no-such-tty"));
  const std::string error = errorOf<std::runtime_error>([&] { StreamProcessor processor(settings); });
  EXPECT_NE(error.find("no-such-tty: No such file"), std::string::npos) << error;
}

TEST(StreamProcessor, EveryFrameOfTheVirtualDeviceBecomesAShape) {
  const std::string link = tempPath("tty_every");
  VirtualDeviceCounts sent;
  std::thread device([&] {
    std::ostringstream line;
    sent = runVirtualDevice(virtualDevice(link, 1.0), line);
  });
  ASSERT_TRUE(waitForDevice(link, 5.0));
  StreamProcessorSettings settings = liveSettings(link);
  settings.reconnect = false;
  StreamProcessor processor(settings);
  std::uint64_t taken = 0;
  std::optional<LiveState> last;
  while (processor.counts().running || processor.hasNewState())
    if (auto state = processor.takeNewest(0.05)) {
      ++taken;
      last = std::move(state);
    }
  device.join();
  const StreamProcessorCounts counts = processor.counts();
  EXPECT_EQ(counts.error, "");
  EXPECT_EQ(sent.frames_sent, 200u);
  EXPECT_EQ(counts.stats.frames, 200u);
  // Frames that came together with a newer one get no shape; each shape is taken or dropped.
  EXPECT_EQ(counts.shapes + counts.frames_superseded, 200u);
  EXPECT_EQ(taken + counts.states_dropped, counts.shapes);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->sequence, 199);
  EXPECT_EQ(last->shape.centreline.size(), 161u);
  EXPECT_GT(last->received_unix_us, 0u);
}

// A consumer that sends each state on at once takes it on the processor's thread: every shape,
// in order, none through the queue; what it throws stops the thread with its text.
TEST(StreamProcessor, AConsumerOnItsThreadGetsEveryShapeAndNothingIsQueued) {
  const std::string link = tempPath("tty_on_state");
  std::thread device([&] {
    std::ostringstream line;
    runVirtualDevice(virtualDevice(link, 1.0), line);
  });
  ASSERT_TRUE(waitForDevice(link, 5.0));
  StreamProcessorSettings settings = liveSettings(link);
  settings.reconnect = false;
  std::vector<std::uint16_t> sequences;
  std::thread::id on;
  settings.on_state = [&](LiveState&& state) {
    sequences.push_back(state.sequence);
    on = std::this_thread::get_id();
    if (state.sequence == 150) throw std::runtime_error("the consumer failed at frame 150");
  };
  StreamProcessor processor(settings);
  device.join();
  for (int i = 0; i < 300 && processor.counts().running; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const StreamProcessorCounts counts = processor.counts();
  EXPECT_EQ(counts.error, "the consumer failed at frame 150");
  EXPECT_FALSE(processor.hasNewState());
  EXPECT_EQ(counts.states_dropped, 0u);
  ASSERT_GT(sequences.size(), 50u);
  EXPECT_EQ(sequences.back(), 150);
  EXPECT_TRUE(std::is_sorted(sequences.begin(), sequences.end()));
  EXPECT_NE(on, std::this_thread::get_id());
}

TEST(StreamProcessor, FramesThatDoNotFitTheInstrumentStopTheThreadWithAClearError) {
  const std::string link = tempPath("tty_eight");
  std::thread device([&] {
    std::ostringstream line;
    runVirtualDevice(virtualDevice(link, 0.5, 8), line);
  });
  ASSERT_TRUE(waitForDevice(link, 5.0));
  StreamProcessorSettings settings = liveSettings(link);
  settings.reconnect = false;
  StreamProcessor processor(settings);
  device.join();
  for (int i = 0; i < 300 && processor.counts().running; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_NE(processor.counts().error.find("the device's frames do not have the instrument's 32 sensors ("),
            std::string::npos) << processor.counts().error;
}

// The device goes away and comes back under its --link name 20 times while the processor
// records: it recovers every time and the recording keeps every frame the device sent.
TEST(StreamProcessor, RecoversFrom20DisconnectsAndTheRecordingKeepsEveryFrame) {
  constexpr int kReopenings = 20;
  const std::string link = tempPath("tty_reopen"), recording = tempPath("reopen.fnrec");
  std::uint64_t sent = 0, unsent = 0;
  std::atomic<int> runs_done{0};
  std::thread device([&] {
    for (int run = 0; run <= kReopenings; ++run) {
      std::ostringstream line;
      const VirtualDeviceCounts c = runVirtualDevice(virtualDevice(link, 0.25), line);
      sent += c.frames_sent;
      unsent += c.frames_unsent;
      ++runs_done;
    }
  });
  ASSERT_TRUE(waitForDevice(link, 5.0));
  StreamProcessorSettings settings = liveSettings(link);
  settings.record_path = recording;
  StreamProcessor processor(settings);
  device.join();
  ASSERT_TRUE(waitForFrames(processor, sent, 5.0)) << processor.counts().stats.frames << " of " << sent;
  processor.stop();
  const StreamProcessorCounts counts = processor.counts();
  EXPECT_EQ(counts.error, "");
  EXPECT_EQ(counts.reconnects, kReopenings);
  EXPECT_EQ(unsent, 0u);
  EXPECT_EQ(sent, (kReopenings + 1) * 50u);
  EXPECT_EQ(counts.stats.frames, sent);
  EXPECT_EQ(counts.stats.dropped_frames, 0u);

  RecordingReader reader(recording);
  DecodedFrame frame;
  std::uint64_t stored = 0;
  while (reader.nextFrame(frame)) ++stored;
  EXPECT_EQ(stored, sent);
  EXPECT_EQ(reader.segment(), kReopenings);
  EXPECT_EQ(reader.storedStats().dropped_frames, 0u);
  std::filesystem::remove(recording);
}
