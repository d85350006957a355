// Slow rotations that a rest detector can take for rest (core/sim/sensor_rotation.h): steady
// turns of 0.5-5 deg/s, a +-34 deg roll, a 10 deg turn then still, about a horizontal, a tilted and
// the vertical axis. A steady slow rotation once passed for rest and was learnt as gyro bias
// (3.5 to 73 deg of error on clean signals).
#include <gtest/gtest.h>

#include "tests/core/orientation/slow_rotation_suite.h"

using namespace flexnav;
using flexnav::testing::datasheetNoiseAndBias;
using flexnav::testing::runSlowRotationSuite;
using flexnav::testing::worstOf;

TEST(SlowRotation, CleanSignalsStayWithinATenthOfADegree) {
  const auto errors = runSlowRotationSuite(SensorNoise{});
  ASSERT_EQ(errors.size(), 15u);
  for (const auto& e : errors) EXPECT_LT(e.max_deg, 0.1) << e.name;  // measured: 0.03 at worst
}

TEST(SlowRotation, DatasheetNoiseAndA03DegPerSecondBiasStayWithin2Degrees) {
  const auto errors = runSlowRotationSuite(datasheetNoiseAndBias());
  for (const auto& e : errors) {
    EXPECT_LT(e.max_deg, 2.0) << e.name;  // measured: 1.14 at worst (1.57 with the bias learnt at rest only)
    EXPECT_LT(e.rms_deg, 1.2) << e.name;
  }
  EXPECT_LT(worstOf(errors), 2.0);
}

TEST(SlowRotation, WithoutAStillStartTheBiasIsLearntInMotion) {
  const auto errors = runSlowRotationSuite(datasheetNoiseAndBias(), {}, 3.0, 0.0);
  for (const auto& e : errors) EXPECT_LT(e.max_deg, 2.0) << e.name;  // measured: 1.54 at worst (5.68 before)
}

namespace {

struct RestCount {
  int while_still = 0, while_turning = 0;
  Eigen::Vector3d bias_error_radps;
};

RestCount restDuring(const SensorRotationCase& c) {
  const SensorRecording r = simulateSensorRotation(c, flexnav::testing::suiteStart(), 100.0, datasheetNoiseAndBias(), 5);
  Ahrs ahrs;
  RestCount count;
  for (const ImuSample& s : r.samples) {
    ahrs.update(s.gyro_radps, s.accel_mps2, s.mag_uT, 0.01);
    // The turn starts at 5 s; the low-passed directions need a moment to show it.
    if (s.t_s <= 5.0) count.while_still += ahrs.atRest() ? 1 : 0;
    if (s.t_s > 5.5) count.while_turning += ahrs.atRest() ? 1 : 0;
  }
  count.bias_error_radps = ahrs.gyroBias() - datasheetNoiseAndBias().gyro_bias_radps;
  return count;
}

}  // namespace

TEST(SlowRotation, ASteadyTurnAboutGravityIsNotRestButAStillSensorIs) {
  // About the vertical the accelerometer sees nothing; only the field's horizontal part turns.
  const std::vector<SensorRotationCase> suite = slowRotationSuite();
  ASSERT_EQ(suite[11].name.rfind("vertical steady 2.0", 0), 0u) << suite[11].name;
  const RestCount fast = restDuring(suite[11]);
  // Of the 5 s still start, after the 1.5 s the low-passes need and 1 s of steadiness.
  EXPECT_GT(fast.while_still, 150);
  EXPECT_EQ(fast.while_turning, 0);
  EXPECT_LT(fast.bias_error_radps.norm() * kRadToDeg, 0.15);  // learnt while still, kept while turning: 0.105
  // At 0.5 deg/s the field's noise hides the turn for a while: part of it passes for rest, but the
  // turn the fields saw is taken out of the rest's rate, so the bias stays learnt.
  ASSERT_EQ(suite[10].name.rfind("vertical steady 0.5", 0), 0u) << suite[10].name;
  const RestCount slow = restDuring(suite[10]);
  EXPECT_LT(slow.while_turning, 6000 * 0.4);
  EXPECT_LT(slow.bias_error_radps.norm() * kRadToDeg, 0.15);
}
