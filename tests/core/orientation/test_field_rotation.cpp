// A field that does not turn with the world as the gyro says the sensor turns: a magnet fixed to
// the sensor, a magnetometer that repeats one reading, one held at its range's end. Before the
// rotation test, each of these took the orientation 20 to 126 deg off within a minute (a field
// that stayed changed for 20 s was taken as the new normal, and the heading followed the sensor).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/common/units.h"
#include "core/orientation/ahrs.h"
#include "core/orientation/field_rotation_check.h"
#include "core/sim/sensor_rotation.h"
#include "tests/core/orientation/broken_magnetometer.h"
#include "tests/core/orientation/slow_rotation_suite.h"

using namespace flexnav;

namespace {

const Eigen::Vector3d kEarth_uT(0.0, 20.0, -45.0);  // ENU, a mid-latitude field

// The sensor turns about x, then y, then z (10 s each at 6 deg/s); `reading` makes the field it
// reads from the world's field in its frame and the time.
template <class Reading>
FieldVerdict verdictAfterTurns(Reading reading, Eigen::Vector3d* offset = nullptr) {
  FieldRotationCheck check;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // sensor to world
  const double period = 0.01, rate = 6.0 * kDegToRad;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d w = rate * Eigen::Vector3d::Unit(i / 1000);
    q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(rate * period, w.normalized()))).normalized();
    check.update(w, reading(q.conjugate() * kEarth_uT, i * period), period);
  }
  if (offset) *offset = check.offset();
  return check.verdict();
}

}  // namespace

TEST(FieldRotationCheck, TheWorldsFieldTurnsWithTheWorld) {
  EXPECT_EQ(verdictAfterTurns([](const Eigen::Vector3d& world, double) { return world; }), FieldVerdict::kWorld);
  // Bent by steel that stays where it is: still the world's.
  EXPECT_EQ(verdictAfterTurns([](const Eigen::Vector3d& world, double) { return Eigen::Vector3d(1.3 * world); }),
            FieldVerdict::kWorld);
}

TEST(FieldRotationCheck, AReadingThatStaysPutFollowsTheSensor) {
  EXPECT_EQ(verdictAfterTurns([](const Eigen::Vector3d&, double) { return Eigen::Vector3d(5.0, 20.0, -40.0); }),
            FieldVerdict::kFollowsSensor);
  // A magnet ten times the Earth's field on the sensor, no offset estimate that explains it
  // within the first two axes' turns.
  const Eigen::Vector3d magnet(300.0, -200.0, 350.0);
  EXPECT_NE(verdictAfterTurns([&](const Eigen::Vector3d& world, double t) { return t < 15.0 ? world : world + magnet; }),
            FieldVerdict::kWorld);
}

TEST(FieldRotationCheck, AnOffsetFixedToTheSensorIsFoundOnceTheTurnsSpanEveryAxis) {
  const Eigen::Vector3d magnet(30.0, -20.0, 25.0);  // uT, about the Earth's field
  Eigen::Vector3d offset;
  EXPECT_EQ(verdictAfterTurns([&](const Eigen::Vector3d& world, double) { return world + magnet; }, &offset),
            FieldVerdict::kWorldOffset);
  EXPECT_LT((offset - magnet).norm(), 0.5) << offset.transpose();  // noise-free: exact to rounding
}

namespace {

// The slow-rotation suite's rolls (+-34 deg, 37 s period) with datasheet noise and a 0.3 deg/s
// gyro bias; from 10 s on the magnetometer reads `kind`.
double worstWith(const std::string& kind, size_t suite_case, bool* finite) {
  const SensorRotationCase c = slowRotationSuite()[suite_case];
  SensorRecording r = simulateSensorRotation(c, flexnav::testing::suiteStart(), 100.0, flexnav::testing::datasheetNoiseAndBias(), 7);
  flexnav::testing::breakMagnetometer(r.samples, kind);
  Ahrs ahrs;
  double worst = 0.0;
  for (size_t i = 0; i < r.samples.size(); ++i) {
    const ImuSample& s = r.samples[i];
    ahrs.update(s.gyro_radps, s.accel_mps2, s.mag_uT, 0.01);
    *finite = *finite && ahrs.orientation().coeffs().allFinite();
    if (s.t_s >= 3.0) worst = std::max(worst, Eigen::AngleAxisd(ahrs.orientation() * r.truth[i].conjugate()).angle() * kRadToDeg);
  }
  return worst;
}

}  // namespace

TEST(FieldRotationCheck, AMagnetOnTheSensorOrADeadMagnetometerLeavesTheGyroAndAccelerometer) {
  ASSERT_EQ(slowRotationSuite()[3].name.rfind("horizontal roll", 0), 0u);
  ASSERT_EQ(slowRotationSuite()[8].name.rfind("tilted roll", 0), 0u);
  for (size_t suite_case : {3u, 8u}) {
    for (const std::string kind : {"magnet 30 uT", "magnet 200 uT", "stuck", "saturated", "vanished"}) {
      bool finite = true;
      // Measured: 2.3 to 3.9 deg (the gyro's 0.3 deg/s bias, learnt about the horizontal axes
      // only, over 70 s without a heading); before: 20 to 98 deg.
      EXPECT_LT(worstWith(kind, suite_case, &finite), 5.0) << kind << ", " << slowRotationSuite()[suite_case].name;
      EXPECT_TRUE(finite) << kind;
    }
  }
}
