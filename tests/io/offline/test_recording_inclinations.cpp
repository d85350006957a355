// A recording's inclinations through the replay smoother (io/offline/recording_inclinations.h),
// read ahead of its shapes: one up per sensor per frame the shapes take, none across a reopened
// device; the replay's shapes use them.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/files/input_paths.h"
#include "io/offline/recording_inclinations.h"
#include "io/offline/recording_shapes.h"
#include "tests/io/live/live_chain.h"

using namespace flexnav;
using flexnav::testing::tempPath;

namespace {

ChainShapeSetup rockingSetup(const std::string& path) {
  ChainShapeSetup setup = recordingShapeSetup(path, RecordingReader(path).header(), "", "");
  setup.settings.cradle_s = 0.0;  // the virtual device's chain rocks from its first frame
  setup.settings.look_ahead_s = 1.0;
  return setup;
}

}  // namespace

TEST(RecordingInclinations, OneUnitUpPerSensorPerFrameAndTheReplayUsesThem) {
  const std::string path = tempPath("flexnav_ups.fnrec");
  flexnav::testing::writeRecording(path, 600, 200.0, fileText(flexnav::testing::demoInstrumentPath(), "instrument"));
  const ChainShapeSetup setup = rockingSetup(path);
  const auto ups = recordingUps(path, setup);
  ASSERT_TRUE(ups);
  ASSERT_EQ(ups->size(), 32u);
  for (const auto& sensor : *ups) {
    ASSERT_EQ(sensor.size(), 600u);
    for (const Eigen::Vector3d& up : sensor) ASSERT_NEAR(up.norm(), 1.0, 1e-9);
  }
  RecordingShapeOptions options;
  options.settings = setup.settings;
  const RecordingShapes smoothed = shapesOfRecording(path, options);
  options.settings.smooth_inclination = false;
  const RecordingShapes forward = shapesOfRecording(path, options);
  ASSERT_EQ(smoothed.shapes.size(), forward.shapes.size());
  ASSERT_EQ(smoothed.shapes.size(), 30u);  // 3 s, one every 0.1 s
  for (std::size_t k = 0; k < smoothed.shapes.size(); ++k)  // each shape its frame's sequence, the first at 0 s too
    EXPECT_EQ(smoothed.sequences[k], 20 * k) << k;
  double moved_mm = 0.0;
  for (std::size_t k = 0; k < smoothed.shapes.size(); ++k)
    moved_mm = std::max(moved_mm, (smoothed.shapes[k].shape.centreline.back().position_mm -
                                   forward.shapes[k].shape.centreline.back().position_mm).norm());
  EXPECT_GT(moved_mm, 0.01);  // the rocking chain's inclination lag, taken out
  EXPECT_LT(moved_mm, 20.0);
  std::filesystem::remove(path);
}

TEST(RecordingInclinations, NoneAcrossAReopenedDeviceOrForALoneFrame) {
  const std::string path = tempPath("flexnav_ups_restart.fnrec");
  const std::string instrument = fileText(flexnav::testing::demoInstrumentPath(), "instrument");
  {
    RecordingWriter writer(path, flexnav::testing::testHeader(32, instrument));
    RawChainGenerator generator(32, 200.0, MemsSpec::idealQuantised(), EarthModel(), 3);
    for (int i = 0; i < 200; ++i) {
      if (i == 100) writer.addRestart();
      writer.addFrame(flexnav::testing::generatedFrame(generator, i, 200.0), 1'700'000'000'000'000ull + static_cast<std::uint64_t>(i) * 5000);
    }
    writer.flush();
  }
  EXPECT_FALSE(recordingUps(path, rockingSetup(path)));
  flexnav::testing::writeRecording(path, 1, 200.0, instrument);
  EXPECT_FALSE(recordingUps(path, rockingSetup(path)));
  std::filesystem::remove(path);
}
