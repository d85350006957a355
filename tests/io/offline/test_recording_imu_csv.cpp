// A recording as the IMU chain CSV: one row per sensor per frame, t from the first frame, counts
// times the recorded instrument's raw_scale (or the counts themselves without an instrument), the
// units and the recording's damage said in # lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/files/csv_table.h"
#include "io/offline/recording_imu_csv.h"
#include "tests/io/live/live_chain.h"

using namespace flexnav;
using flexnav::testing::tempPath;

namespace {

// 10 frames at 200 Hz of 2 sensors; sensor s, axis a holds 100 s + 10 a + frame.
void writeCountsRecording(const std::string& path, const std::string& instrument_json) {
  RecordingWriter writer(path, flexnav::testing::testHeader(2, instrument_json));
  for (std::uint16_t n = 0; n < 10; ++n) {
    DecodedFrame frame;
    frame.sequence = n;
    frame.timestamp_us = 1'000'000 + 5000u * n;
    for (int s = 0; s < 2; ++s) {
      RawCounts counts{};
      for (int a = 0; a < 9; ++a) counts[a] = static_cast<std::int16_t>(100 * s + 10 * a + n);
      frame.sensors.push_back(counts);
    }
    writer.addFrame(frame, 1'700'000'000'000'000ull + 5000u * n);
  }
}

std::string text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace

TEST(RecordingImuCsv, PhysicalUnitsFromTheRecordedRawScaleOneRowPerSensorPerFrame) {
  const std::string rec = tempPath("scaled.fnrec"), csv = tempPath("scaled.csv");
  writeCountsRecording(rec, R"({"raw_scale":{"accel_mps2_per_count":0.01,"gyro_radps_per_count":0.001,"mag_uT_per_count":0.5}})");
  EXPECT_EQ(exportImuChainCsv(rec, csv, scanRecordingDamage(rec)), 20u);
  EXPECT_NE(text(csv).find("# physical units (m/s^2, rad/s, uT) = counts x 0.01, 0.001, 0.5 per count (the instrument's raw_scale)"),
            std::string::npos);
  const CsvTable table = CsvTable::read(csv);
  ASSERT_EQ(table.rows(), 20u);
  const std::size_t row = 2 * 3 + 1;  // frame 3, sensor 1
  EXPECT_NEAR(table.value(row, table.column("t")), 0.015, 1e-9);
  EXPECT_EQ(table.value(row, table.column("sensor")), 1.0);
  EXPECT_NEAR(table.value(row, table.column("ax")), 0.01 * 103, 1e-9);
  EXPECT_NEAR(table.value(row, table.column("gy")), 0.001 * (100 + 40 + 3), 1e-9);
  EXPECT_NEAR(table.value(row, table.column("mz")), 0.5 * (100 + 80 + 3), 1e-9);
  for (const std::string& path : {rec, csv}) std::filesystem::remove(path);
}

TEST(RecordingImuCsv, RawCountsWithoutAnInstrumentAndTheDamageSaid) {
  const std::string rec = tempPath("bare.fnrec"), csv = tempPath("bare.csv");
  writeCountsRecording(rec, "");
  EXPECT_EQ(scanRecordingDamage(rec).spans, 0);
  RecordingDamage damage;
  damage.spans = 1, damage.bytes = 610, damage.first_offset = 6900;
  EXPECT_EQ(exportImuChainCsv(rec, csv, damage), 20u);
  const std::string written = text(csv);
  EXPECT_NE(written.find("# raw int16 counts, not physical units"), std::string::npos);
  EXPECT_NE(written.find("# damaged recording: 1 damaged span (610 bytes from byte 6900) skipped; the frames there are lost"),
            std::string::npos);
  const CsvTable table = CsvTable::read(csv);
  EXPECT_EQ(table.value(19, table.column("mz")), 100 + 80 + 9);  // the last frame's sensor 1, as sent
  for (const std::string& path : {rec, csv}) std::filesystem::remove(path);
}
