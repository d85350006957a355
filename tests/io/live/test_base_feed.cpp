// The tracked base from an OpenIGTLink server made with the OpenIGTLink library (as PlusServer):
// the feed picks the named tool out of the stream and reads it at any time, reconnects after the
// server drops it; the live shape's insertion depth follows the base as sent, the recording holds
// the base and its replay follows it too; bad addresses are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <functional>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "core/common/pose_check.h"
#include "io/sim/virtual_device.h"
#include "io/live/base_feed.h"
#include "io/offline/recording_shapes.h"
#include "io/live/stream_processor.h"
#include "io/recording/recording.h"
#include "io/transport/host_clock.h"
#include "tests/error_text.h"
#include "tests/io/igtl/igtl_test_server.h"
#include "tests/io/igtl/wait_for.h"

using namespace flexnav;
using flexnav::testing::errorOf;
using flexnav::testing::IgtlPoseSender;
using flexnav::testing::waitFor;

namespace {

const double kStart_s =
    std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
constexpr double kSpeed_mmps = 20.0;

std::string demoInstrumentPath() { return std::string(FLEXNAV_SOURCE_DIR) + "/resources/instruments/demo_colonoscope.json"; }

// The demo instrument's base, pushed along its own axis at 20 mm/s from the test's start.
Pose movingBase(const Pose& rest, double unix_s) {
  Pose pose = rest;
  pose.position_mm += rest.orientation * Eigen::Vector3d::UnitX() * (kSpeed_mmps * (unix_s - kStart_s));
  return pose;
}

double depthAt(std::uint64_t unix_us) { return kSpeed_mmps * (unix_us * 1e-6 - kStart_s); }

struct IgnoreSigpipe {
  IgnoreSigpipe() { std::signal(SIGPIPE, SIG_IGN); }  // the test server writes to clients that left
} ignore_sigpipe;

struct TrackedRun {
  ChainShapeSetup setup;
  std::string base_address, recording;
  std::vector<LiveState> states;
  std::string error;
};

// The demo instrument streamed by the virtual device over a pty for `seconds` at 200 Hz, its base
// pushed along its axis (movingBase) and sent over OpenIGTLink, all through the stream processor
// and recorded. The first frames may come before the first pose (the fixed base then).
TrackedRun runWithTrackedBase(const std::string& name, double seconds, std::function<void(std::uint64_t)> on_frame_due = {}) {
  TrackedRun run;
  run.setup = readChainShapeSetup(demoInstrumentPath(), "");
  run.setup.settings.cradle_s = 0.0;  // the virtual device rocks from its first sample
  run.setup.settings.every_s = 0.0;
  const Pose rest = run.setup.instrument.base;
  IgtlPoseSender sender("BaseToTracker", [&](double t) { return movingBase(rest, t); });
  const std::string stem = (std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()))).string();
  std::thread device([&] {
    VirtualDeviceSettings s;
    s.seconds = seconds;
    s.rate_hz = 200.0;
    s.link_path = stem + ".tty";
    s.mems = MemsSpec::idealQuantised();
    s.on_frame_due = std::move(on_frame_due);
    std::ostringstream line;
    runVirtualDevice(s, line);
  });
  if (!waitForDevice(stem + ".tty", 5.0)) {
    device.join();
    run.error = "no device";
    return run;
  }
  StreamProcessorSettings settings;
  settings.device = stem + ".tty";
  settings.setup = run.setup;
  settings.reconnect = false;
  settings.record_path = run.recording = stem + ".fnrec";
  settings.base_address = run.base_address = "127.0.0.1:" + std::to_string(sender.port()) + ":BaseToTracker";
  StreamProcessor processor(settings);
  while (processor.counts().running || processor.hasNewState())
    if (auto state = processor.takeNewest(0.05)) run.states.push_back(std::move(*state));
  device.join();
  run.error = processor.counts().error;
  return run;
}

}  // namespace

TEST(BaseFeed, ReadsTheNamedToolAtAnyTimeAndReconnectsAfterADrop) {
  const Pose rest;
  IgtlPoseSender sender("BaseToTracker", [&](double t) { return movingBase(rest, t); });
  BaseFeed feed("127.0.0.1:" + std::to_string(sender.port()) + ":BaseToTracker");
  ASSERT_TRUE(waitFor([&] { return feed.counts().poses >= 20; }, 5.0));
  const std::uint64_t now = unixNow_us() - 20000;  // between poses already received
  const std::optional<Pose> pose = feed.at(now);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->position_mm.x(), depthAt(now), 0.01);   // interpolated: float matrices, 5 ms apart
  EXPECT_NEAR(pose->position_mm.y(), 0.0, 1e-6);           // the stylus at x = 10 m was passed over
  EXPECT_FALSE(feed.at(0)->position_mm.x() > depthAt(unixNow_us()));
  sender.dropClient();
  ASSERT_TRUE(waitFor([&] { return feed.counts().connects == 2 && feed.counts().connected; }, 5.0));
  const std::vector<TrackedPose> taken = feed.takeNew();
  EXPECT_GE(taken.size(), 20u);
  EXPECT_TRUE(feed.takeNew().size() < taken.size());
  for (const TrackedPose& p : taken) EXPECT_NEAR(p.received_unix_us, p.unix_us, 200000.0);
}

TEST(BaseFeed, RefusesMalformedAddresses) {
  EXPECT_EQ(errorOf<std::invalid_argument>([] { BaseFeed f("127.0.0.1:18944"); }),
            "'127.0.0.1:18944' is not HOST:PORT:NAME (e.g. 127.0.0.1:18944:BaseToTracker)");
  EXPECT_EQ(errorOf<std::invalid_argument>([] { BaseFeed f("host:0:Base"); }), "'host:0:Base': the port '0' is not 1 to 65535");
  EXPECT_EQ(errorOf<std::invalid_argument>([] { BaseFeed f("host:12x:Base"); }), "'host:12x:Base': the port '12x' is not 1 to 65535");
  EXPECT_EQ(errorOf<std::invalid_argument>([] { BaseFeed f("host:1:"); }), "'host:1:': the transform name has 1 to 20 characters");
  EXPECT_EQ(errorOf<std::invalid_argument>([] { BaseFeed f("host:1:ABaseNameLongerThan20"); }),
            "'host:1:ABaseNameLongerThan20': the transform name has 1 to 20 characters");
  EXPECT_EQ(errorOf<std::invalid_argument>([] { BaseFeed f(":1:Base"); }), "':1:Base' is not HOST:PORT:NAME (e.g. 127.0.0.1:18944:BaseToTracker)");
}

TEST(BaseFeed, TheLiveShapeFollowsTheTrackedBaseAndTheRecordingAndItsReplayHoldIt) {
  const TrackedRun run = runWithTrackedBase("flexnav_base_", 1.5);
  ASSERT_EQ(run.error, "");
  const std::vector<LiveState>& states = run.states;
  const Pose rest = run.setup.instrument.base;
  ASSERT_GT(states.size(), 50u);
  // A frame newer than the newest pose holds that pose: the base lags the sent one by the sender's
  // delay, which on a loaded machine reaches tens of ms. Mostly on it. Each shape's base is judged
  // where it sits (arc 0 along the axis), not by its depth from the first shape's, which would add
  // that one frame's delay to all.
  const Eigen::Vector3d axis = rest.orientation * Eigen::Vector3d::UnitX();
  const auto baseAlong = [&](const LiveState& s) { return (s.shape.centreline.front().position_mm - rest.position_mm).dot(axis); };
  std::vector<double> errors_mm;
  for (const LiveState& s : states) {
    errors_mm.push_back(baseAlong(s) - depthAt(s.received_unix_us));
    EXPECT_NEAR(s.depth_mm - states.front().depth_mm, baseAlong(s) - baseAlong(states.front()), 0.01);  // the depth is the base's
  }
  std::sort(errors_mm.begin(), errors_mm.end());
  const double lag_mm = kSpeed_mmps * 0.25;  // 250 ms of motion
  EXPECT_GT(errors_mm.front(), -lag_mm);
  EXPECT_LT(errors_mm.back(), lag_mm);
  EXPECT_LT(std::abs(errors_mm[errors_mm.size() / 2]), 0.25);  // the median: interpolated between poses 5 ms apart
  EXPECT_NEAR(states.back().depth_mm, kSpeed_mmps * 1.5, 6.0);  // 1.5 s of stream, started within 0.3 s
  // The base sits where it was sent: arc 0 of the centreline.
  const LiveState& last = states.back();
  EXPECT_NEAR((last.shape.centreline.front().position_mm - movingBase(rest, last.received_unix_us * 1e-6).position_mm).norm(), 0.0, lag_mm);

  RecordingReader reader(run.recording);
  EXPECT_EQ(reader.header().base_source, run.base_address);
  DecodedFrame frame;
  while (reader.nextFrame(frame)) {
  }
  EXPECT_GE(reader.basePoses().size(), 200u);  // 1.5 s at 200 Hz, less a start
  EXPECT_EQ(reader.damage().spans, 0);
  RecordingShapeOptions options;
  options.settings = run.setup.settings;
  const RecordingShapes replay = shapesOfRecording(run.recording, options);
  ASSERT_GE(replay.shapes.size(), 10u);
  EXPECT_NEAR(replay.shapes.back().depth_mm, states.back().depth_mm, 1.0);
  std::filesystem::remove(run.recording);
}

// The link stalls for 400 ms (the device's frames wait, then come in a burst): each frame is still
// placed on the host's clock where it was sampled, not when it arrived late, and so matched with
// the base where it was then, live and in the recording.
TEST(BaseFeed, FramesThatArriveLateAreMatchedWithTheBaseWhenTheyWereSampled) {
  const TrackedRun run = runWithTrackedBase("flexnav_stall_", 2.0, [](std::uint64_t index) {
    if (index == 200) std::this_thread::sleep_for(std::chrono::milliseconds(400));
  });
  ASSERT_EQ(run.error, "");
  const std::vector<LiveState>& states = run.states;

  // Every frame's host time less its stamp: one offset, the late frames' too (400 ms before).
  RecordingReader reader(run.recording);
  DecodedFrame frame;
  std::uint64_t host_us = 0;
  std::vector<double> offsets_us;
  while (reader.nextFrame(frame, &host_us)) offsets_us.push_back(static_cast<double>(host_us) - static_cast<double>(frame.timestamp_us));
  std::filesystem::remove(run.recording);
  ASSERT_GE(offsets_us.size(), 390u);
  std::vector<double> sorted = offsets_us;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  EXPECT_LT(sorted.back() - median, 25000.0);  // a loaded host's jitter; arrival times were 400 ms late
  EXPECT_GT(sorted.front() - median, -25000.0);
  // And the shapes' depths there: the base where it was when the frame was sampled.
  for (const LiveState& s : states) {
    if (s.sequence < 200 || s.sequence > 300) continue;
    const auto sampled_us = static_cast<std::uint64_t>(static_cast<double>(s.timestamp_us) + median);
    EXPECT_NEAR(s.depth_mm, depthAt(sampled_us) - depthAt(states.front().received_unix_us), 2.0);
  }
}

// A tracker whose every 4th TRANSFORM lies (a zero matrix, one scaled 1000x, 3.4e38 mm, NaN, a
// stamp 3 years ahead): the feed uses none of them and counts each by its reason; every pose it
// keeps is the tool where it was sent, and the base moves on with the tracker after the stamp
// ahead (it held that pose before).
TEST(BaseFeed, ATrackerThatLiesIsRefusedPoseByPoseAndTheBaseMovesOn) {
  const Pose rest;
  IgtlPoseSender sender("BaseToTracker", [&](double t) { return movingBase(rest, t); }, 5, flexnav::testing::cyclingLies(4));
  BaseFeed feed("127.0.0.1:" + std::to_string(sender.port()) + ":BaseToTracker");
  ASSERT_TRUE(waitFor([&] { return feed.counts().received >= 100; }, 10.0));
  const BaseFeedCounts c = feed.counts();
  EXPECT_GE(c.refused.not_rigid, 8u);  // of the first 100: 5 zero and 5 scaled
  EXPECT_GE(c.refused.beyond_1km, 5u);
  EXPECT_GE(c.refused.not_finite, 4u);
  EXPECT_GE(c.refused.stamp_off_clock, 4u);
  EXPECT_EQ(c.refused.stamp_repeated, 0u);
  EXPECT_GE(c.poses, 3 * c.received / 4 - 2);
  EXPECT_LE(c.poses + c.refused.total(), c.received);
  const std::vector<TrackedPose> taken = feed.takeNew();
  ASSERT_GE(taken.size(), 70u);
  for (const TrackedPose& p : taken) {
    ASSERT_EQ(poseFault(p.pose.position_mm, p.pose.orientation), PoseFault::kNone);
    EXPECT_NEAR(p.pose.position_mm.x(), depthAt(p.unix_us), 1e-3);
    EXPECT_NEAR(p.pose.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-6);
  }
  const std::uint64_t now = unixNow_us() - 20000;
  EXPECT_NEAR(feed.at(now)->position_mm.x(), depthAt(now), 0.01);
}
