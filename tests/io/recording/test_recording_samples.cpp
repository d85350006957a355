// A recording's samples in physical units, as `calibrate --chain REC.fnrec` reads them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "core/common/units.h"
#include "io/recording/recording.h"
#include "io/recording/recording_samples.h"
#include "tests/error_text.h"

using namespace flexnav;

namespace {

const std::string kSample = std::string(FLEXNAV_SOURCE_DIR) + "/resources/recordings/virtual_colonoscope_1.5s.fnrec";

TEST(RecordingSamples, EverySensorsSamplesInPhysicalUnitsOnTheDeviceClock) {
  const auto samples = samplesOfRecording(kSample);
  ASSERT_EQ(samples.size(), 32u);
  for (const auto& [sensor, list] : samples) {
    ASSERT_EQ(list.size(), 150u) << "sensor " << sensor;
    EXPECT_NEAR(list.front().t_s, 0.0, 1e-9);
    EXPECT_NEAR(list.back().t_s, 1.49, 1e-6);  // 100 Hz
    for (const ImuSample& s : list) {
      EXPECT_EQ(s.sensor, sensor);
      EXPECT_NEAR(s.accel_mps2.norm(), kStandardGravity_mps2, 0.1);  // rocking a few degrees, error-free
      EXPECT_NEAR(s.mag_uT.norm(), 50.0, 1.0);
      EXPECT_LT(s.gyro_radps.norm(), 1.0);
    }
  }
  EXPECT_TRUE(isRecordingPath(kSample));
  EXPECT_FALSE(isRecordingPath("imu.csv"));
}

TEST(RecordingSamples, ARecordingWithoutItsInstrumentOrFramesIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / ("flexnav_samples_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string bare = (dir / "bare.fnrec").string();
  {
    RecordingReader reader(kSample);
    RecordingHeader header = reader.header();
    header.instrument_json.clear();
    RecordingWriter writer(bare, header);
    DecodedFrame frame;
    std::uint64_t received = 0;
    while (reader.nextFrame(frame, &received)) writer.addFrame(frame, received);
  }
  EXPECT_NE(flexnav::testing::errorOf<std::runtime_error>([&] { samplesOfRecording(bare); }).find("has no instrument"), std::string::npos);
  const std::string missing = (dir / "missing.fnrec").string();
  EXPECT_NE(flexnav::testing::errorOf<std::runtime_error>([&] { samplesOfRecording(missing); }).find(missing), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
