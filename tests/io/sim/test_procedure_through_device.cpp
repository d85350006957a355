// A simulated procedure through the whole live path (io/sim/procedure_through_device.h): every
// frame the virtual device sends arrives, the simulated tracker's base poses with it, the
// recording holds them, and the live shapes kept are those at the truth's times.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"
#include "io/files/instrument_json.h"
#include "io/recording/recording.h"
#include "io/sim/procedure_through_device.h"

using namespace flexnav;

TEST(ProcedureThroughDevice, EveryFrameArrivesWithTheBaseAndTheLiveShapesAreAtTheTruthsTimes) {
  const InstrumentConfig scope = makeUniformChain("t", 500, 10, 5, 100, 50);
  SimulationSettings settings;
  settings.rate_hz = 20.0;
  settings.centreline_every_s = 0.5;
  const SimulationResult result = simulateChain(*makeCradleScenario(scope, 5.0, 30.0, 4), scope, settings);
  ChainShapeSetup setup = chainShapeSetupOf(instrumentToJson(scope), "instrument", "", "");
  setup.settings.cradle_s = 0.0;
  DeviceRunSettings run;
  run.speed = 10.0;
  run.record_path = (std::filesystem::temp_directory_path() / ("flexnav_procedure_" + std::to_string(::getpid()) + ".fnrec")).string();
  const DeviceRunResult got = runThroughDevice(result, settings, setup, run);
  EXPECT_EQ(got.sent.frames_sent, 101u);  // 5 s at 20 Hz, both ends
  EXPECT_EQ(got.received.stats.frames, 101u);
  EXPECT_EQ(got.received.stats.dropped_frames, 0u);
  EXPECT_EQ(got.received.stats.crc_errors, 0u);
  EXPECT_GT(got.received.base.poses, 50u);  // the tracker sends the base with every frame (under its 50 Hz)
  EXPECT_FALSE(got.latencies_ms.empty());
  for (double ms : got.latencies_ms) EXPECT_GE(ms, 0.0);
  ASSERT_FALSE(got.live.empty());
  EXPECT_LE(got.live.size(), result.centrelines.size());
  for (const TimedShape& s : got.live) EXPECT_DOUBLE_EQ(s.t_s, 0.5 * std::round(s.t_s / 0.5)) << "a truth time";
  RecordingReader recorded(run.record_path);
  EXPECT_EQ(recorded.header().sensors, 5);
  std::filesystem::remove(run.record_path);
}
