// The live shape to OpenIGTLink clients: a recording replayed in real time through the stream
// processor to a client made with the OpenIGTLink library gets every shape the server sent (each
// sensor, the centreline), the held transform and the FlexNav STATUS, its header times spaced as
// the device's frames; the summary counts them. A stop or --seconds ends it early; the device
// clock becomes Unix time by the first frame's arrival.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <thread>

#include "io/files/input_paths.h"
#include "io/live/igtl_shape_broadcast.h"
#include "tests/error_text.h"
#include "tests/io/igtl/igtl_test_client.h"
#include "tests/io/live/live_chain.h"

using namespace flexnav;
using namespace flexnav::testing;

namespace {

constexpr int kFrames = 300;       // 1.5 s at 200 Hz
constexpr double kRate_hz = 200.0;

// The recording replayed at its own speed, every shape to every client, on a free port.
IgtlShapeBroadcastSettings replaySettings(const std::string& recording) {
  IgtlShapeBroadcastSettings settings;
  settings.processor.device = "replay:" + recording;
  settings.processor.setup = liveSetup();
  settings.processor.reconnect = false;
  settings.server.port = 0;
  settings.server.max_rate_hz = 0.0;
  Eigen::Matrix4d model_to_tracker = Eigen::Matrix4d::Identity();
  model_to_tracker.topRightCorner<3, 1>() << 10.0, -20.0, 30.0;
  settings.held = {{"ModelToTracker", model_to_tracker}};
  return settings;
}

// Every message a client gets until the server closes.
std::vector<IgtlMessage> receiveAll(int port) {
  IgtlTestClient client(port);
  std::vector<IgtlMessage> got;
  try {
    for (;;) got.push_back(client.next());
  } catch (const std::runtime_error&) {
  }
  return got;
}

}  // namespace

TEST(DeviceUnixTime, TheFirstFrameSetsTheOriginAndLaterOnesKeepTheDevicesSpacing) {
  DeviceUnixTime time;
  EXPECT_EQ(time.unix_us(1'700'000'000'500'000ull, 0.25), 1'700'000'000'500'000ull);
  // A later read arriving late: its frame keeps its place on the device clock, not its arrival.
  EXPECT_EQ(time.unix_us(1'700'000'009'000'000ull, 1.25), 1'700'000'001'500'000ull);
  EXPECT_EQ(time.unix_us(1'700'000'000'000'000ull, 2.0), 1'700'000'002'250'000ull);
}

TEST(IgtlShapeBroadcast, AReplayedRecordingReachesAClientShapeByShapeWithTheHeldTransformAndStatus) {
  const std::string path = tempPath("broadcast.fnrec");
  writeRecording(path, kFrames, kRate_hz, fileText(demoInstrumentPath()));
  auto broadcast = std::make_unique<IgtlShapeBroadcast>(replaySettings(path));
  const int port = broadcast->port();
  std::vector<IgtlMessage> got;
  std::thread client([&] { got = receiveAll(port); });
  std::vector<IgtlShapeBroadcastProgress> progress;
  IgtlShapeBroadcastEvents events;
  events.each_second = [&](const IgtlShapeBroadcastProgress& p) { progress.push_back(p); };
  std::size_t timed = 0;  // states whose timing was handed on
  events.timings = [&](const std::vector<IgtlClientTimings>& taken) {
    for (const IgtlClientTimings& t : taken) timed += t.states.size();
  };
  const std::atomic<bool> stop{false};
  const IgtlShapeBroadcastSummary summary = broadcast->run(stop, events);
  broadcast.reset();  // the server closes: the client has had everything
  client.join();

  RecordProperty("shapes", std::to_string(summary.shapes));
  RecordProperty("states_sent", std::to_string(summary.server.states_sent));
  RecordProperty("latency_p99_us", std::to_string(summary.latency_p99_us));
  EXPECT_EQ(summary.port, port);
  EXPECT_EQ(summary.stream.stats.frames, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(summary.stream.error, "");
  EXPECT_GT(summary.shapes, 100u);  // frames read together make one shape
  EXPECT_LE(summary.shapes, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(summary.server.clients_accepted, 1u);
  EXPECT_LE(summary.server.states_sent, summary.shapes);
  EXPECT_GT(summary.latency_p50_us, 0.0);
  EXPECT_GE(summary.latency_p99_us, summary.latency_p50_us);
  // The one client's figures: every state it got, the pipeline a part of the total.
  ASSERT_EQ(summary.clients.size(), 1u);
  const IgtlClientLatency& one = summary.clients[0];
  EXPECT_EQ(one.states, summary.server.states_sent);
  EXPECT_GT(one.pipeline.p50_us, 0.0);
  EXPECT_LE(one.pipeline.p99_us, one.total.p99_us);
  EXPECT_LE(summary.pipeline_p99_us, summary.latency_p99_us);
  EXPECT_DOUBLE_EQ(one.total.p99_us, summary.latency_p99_us);
  EXPECT_EQ(timed, one.states);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().frames, static_cast<std::uint64_t>(kFrames));  // told again as the stream ends
  EXPECT_EQ(progress.back().clients_now, 1u);
  std::size_t told = 0;  // each state in one progress line's figures
  for (const IgtlShapeBroadcastProgress& p : progress)
    for (const IgtlClientLatency& c : p.clients) told += c.states;
  EXPECT_EQ(told, summary.server.states_sent);

  std::size_t centrelines = 0, tip_poses = 0, held = 0, ok_status = 0;
  std::vector<double> tip_times_s;
  for (const IgtlMessage& m : got) {
    if (m.type == "POLYDATA" && m.name == "Centreline") ++centrelines;
    if (m.type == "TRANSFORM" && m.name == "Sensor31ToTracker") tip_times_s.push_back(m.time_s), ++tip_poses;
    if (m.type == "TRANSFORM" && m.name == "ModelToTracker") {
      ++held;
      igtl::Matrix4x4 matrix;
      m.transform->GetMatrix(matrix);
      EXPECT_FLOAT_EQ(matrix[0][3], 10.0f);
      EXPECT_FLOAT_EQ(matrix[1][3], -20.0f);
      EXPECT_FLOAT_EQ(matrix[2][3], 30.0f);
      EXPECT_FLOAT_EQ(matrix[0][0], 1.0f);
    }
    if (m.type == "STATUS" && m.name == "FlexNav" && m.status->GetCode() == igtl::StatusMessage::STATUS_OK) ++ok_status;
  }
  EXPECT_EQ(centrelines, summary.server.states_sent);  // one client: each state sent is one it got
  EXPECT_EQ(tip_poses, centrelines);
  EXPECT_GE(held, 2u);      // on connecting and every second
  EXPECT_GE(ok_status, 1u); // while frames came
  // Header times: the device clock, 5 ms a frame, however late each read arrived.
  ASSERT_GE(tip_times_s.size(), 2u);
  for (std::size_t i = 1; i < tip_times_s.size(); ++i) {
    const double frames_apart = (tip_times_s[i] - tip_times_s[i - 1]) * kRate_hz;
    EXPECT_NEAR(frames_apart, std::round(frames_apart), 1e-3) << i;
    EXPECT_GE(frames_apart, 0.5) << i;
  }
  EXPECT_NEAR(tip_times_s.back() - tip_times_s.front(), (kFrames - 1) / kRate_hz, 0.1);
  std::filesystem::remove(path);
}

TEST(IgtlShapeBroadcast, EndsAfterItsSecondsOrAtOnceWhenAStopIsAsked) {
  const std::string path = tempPath("broadcast_short.fnrec");
  writeRecording(path, kFrames, kRate_hz, fileText(demoInstrumentPath()));
  IgtlShapeBroadcastSettings settings = replaySettings(path);
  settings.seconds = 0.4;
  const auto start = std::chrono::steady_clock::now();
  const IgtlShapeBroadcastSummary part = IgtlShapeBroadcast(settings).run(std::atomic<bool>{false});
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(part.stream.stats.frames, static_cast<std::uint64_t>(kFrames));  // 0.4 s of 1.5 s
  EXPECT_GT(part.shapes, 0u);
  EXPECT_LT(took_s, 1.2);

  const IgtlShapeBroadcastSummary stopped = IgtlShapeBroadcast(replaySettings(path)).run(std::atomic<bool>{true});
  EXPECT_EQ(stopped.shapes, 0u);
  std::filesystem::remove(path);
}

TEST(IgtlShapeBroadcast, ABadHeldNameOrDeviceFailsBeforeAnythingIsServed) {
  IgtlShapeBroadcastSettings settings = replaySettings(tempPath("none.fnrec"));
  settings.held = {{"ModelToTrackerTransform", Eigen::Matrix4d::Identity()}};  // 23 characters
  EXPECT_NE(errorOf<std::invalid_argument>([&] { IgtlShapeBroadcast broadcast(settings); }).find("1 to 20 characters"),
            std::string::npos);
  settings.held.clear();
  EXPECT_NE(errorOf<std::exception>([&] { IgtlShapeBroadcast broadcast(settings); }), "");
}
