// An IMU chain CSV as the shape pipeline takes it: samples per sensor, the one at the
// accelerometer's range end marked, the chain calibration applied sensor by sensor.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/files/calibrated_imu_chain.h"
#include "tests/error_text.h"

using namespace flexnav;

namespace {

const std::string kDemo = std::string(FLEXNAV_SOURCE_DIR) + "/resources/instruments/demo_colonoscope.json";

std::string written(const std::string& name, const std::string& text) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("flexnav_chain_" + std::to_string(::getpid()) + "_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

const char* kCsv =
    "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz\n"
    "0.00,0,1.0,0.0,9.8,0.02,0.0,0.0,20,0,-40\n"
    "0.00,1,0.0,0.0,9.8,0.0,0.0,0.0,20,0,-40\n"
    "0.01,0,900.0,0.0,9.8,0.02,0.0,0.0,20,0,-40\n"  // far past the ICM-20948's 16 g
    "0.01,1,0.0,0.0,9.8,0.0,0.0,0.0,20,0,-40\n";

std::string triad(const std::string& offset, double norm) {
  return R"({"model":"full","offset":)" + offset + R"(,"matrix":[[1,0,0],[0,1,0],[0,0,1]],"reference_norm":)" +
         std::to_string(norm) + "}";
}

std::string sensor(int id, const std::string& accel_offset, const std::string& gyro_bias) {
  return R"({"id":)" + std::to_string(id) + R"(,"accel":)" + triad(accel_offset, 9.81) + R"(,"mag":)" +
         triad("[0,0,0]", 45.0) + R"(,"gyro":{"bias":)" + gyro_bias + "}}";
}

}  // namespace

TEST(CalibratedImuChain, SamplesPerSensorClippedOnesMarkedAndEachSensorsCalibrationApplied) {
  const std::string csv = written("imu.csv", kCsv);
  const auto raw = readCalibratedImuChain(csv, kDemo, "");
  ASSERT_EQ(raw.size(), 2u);
  ASSERT_EQ(raw.at(0).size(), 2u);
  EXPECT_DOUBLE_EQ(raw.at(0)[0].accel_mps2.x(), 1.0);
  EXPECT_FALSE(raw.at(0)[0].clipped);
  EXPECT_TRUE(raw.at(0)[1].clipped);
  EXPECT_FALSE(raw.at(1)[1].clipped);
  EXPECT_DOUBLE_EQ(raw.at(1)[1].t_s, 0.01);

  const std::string calibration = written(
      "cal.json", R"({"sensors":[)" + sensor(0, "[0.5,0,0]", "[0.02,0,0]") + "," + sensor(1, "[0,0,-0.2]", "[0,0,0]") + "]}");
  const auto calibrated = readCalibratedImuChain(csv, kDemo, calibration);
  EXPECT_NEAR(calibrated.at(0)[0].accel_mps2.x(), 0.5, 1e-12);   // 1.0 less the 0.5 offset
  EXPECT_NEAR(calibrated.at(0)[0].gyro_radps.x(), 0.0, 1e-12);   // the bias taken out
  EXPECT_NEAR(calibrated.at(1)[0].accel_mps2.z(), 10.0, 1e-12);  // 9.8 + 0.2
  EXPECT_TRUE(calibrated.at(0)[1].clipped);                       // marked on the raw sample

  const std::string one_sensor = written("cal1.json", R"({"sensors":[)" + sensor(0, "[0,0,0]", "[0,0,0]") + "]}");
  EXPECT_EQ(flexnav::testing::errorOf([&] { readCalibratedImuChain(csv, kDemo, one_sensor); }), "sensor 1 has no calibration");
  for (const std::string& path : {csv, calibration, one_sensor}) std::filesystem::remove(path);
}
