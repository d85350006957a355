// Reading the simulator's truth as the demo judges against it, by hand: a sensor's true pose at a
// time (core/sim/chain_simulator.h), the calibration errors spread over the sensors
// (core/sim/calibration_truth.h).
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/calibration_truth.h"
#include "core/sim/chain_simulator.h"

using namespace flexnav;

TEST(TruthLookups, ASensorsTruePoseAtTheNearestSampleAndNonePastTheEnd) {
  SimulationResult r;  // 3 sample times at 10 Hz, 2 sensors, time-major
  for (int n = 0; n < 3; ++n)
    for (int sensor = 0; sensor < 2; ++sensor) r.poses.push_back({0.1 * n, sensor, Pose{{static_cast<double>(n), 0, 0}, Eigen::Quaterniond::Identity()}});
  const TruthPose* at = truePoseAt(r, 10.0, 2, 1, 0.1);
  ASSERT_TRUE(at);
  EXPECT_EQ(at, &r.poses[3]);
  EXPECT_EQ(truePoseAt(r, 10.0, 2, 1, 0.149), &r.poses[3]);  // the nearest sample
  EXPECT_EQ(truePoseAt(r, 10.0, 2, 0, 0.2), &r.poses[4]);
  EXPECT_EQ(truePoseAt(r, 10.0, 2, 0, 0.25), nullptr);  // rounds to a 4th sample the run does not have
}

TEST(TruthLookups, CalibrationErrorsSpreadOverTheSensorsInPerCentAndDegreesPerSecond) {
  std::vector<SensorCalibrationError> errors(2);
  errors[0].accel_norm_rel = 0.003;
  errors[1].accel_norm_rel = 0.004;
  errors[0].raw_mag_norm_rel = 0.2;
  errors[0].gyro_bias_dps = 3.0;
  errors[1].gyro_bias_dps = 4.0;
  const ChainCalibrationErrors spread = spreadOverSensors(errors);
  EXPECT_NEAR(spread.accel_pct.max, 0.4, 1e-12);
  EXPECT_NEAR(spread.accel_pct.rms, std::sqrt((0.09 + 0.16) / 2.0), 1e-12);
  EXPECT_NEAR(spread.raw_mag_pct.max, 20.0, 1e-12);
  EXPECT_NEAR(spread.raw_mag_pct.rms, std::sqrt(400.0 / 2.0), 1e-12);
  EXPECT_DOUBLE_EQ(spread.gyro_bias_dps.max, 4.0);
  EXPECT_DOUBLE_EQ(spread.gyro_bias_dps.rms, std::sqrt(12.5));
  EXPECT_EQ(spread.mag_pct.max, 0.0);
  const ChainCalibrationErrors none = spreadOverSensors({});
  EXPECT_EQ(none.accel_pct.rms, 0.0);
  EXPECT_EQ(none.raw_gyro_bias_dps.max, 0.0);
}
