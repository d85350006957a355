// Each shape's own estimate of how far it can be trusted (core/shape/shape_quality.h): the chain's
// doubts on made-up signals with known faults, and on simulated insertions the flag against the
// true error of every shape.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/raw_counts.h"
#include "core/common/units.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_quality.h"
#include "core/shape/shape_trust_report.h"
#include "tests/shape_scenario.h"

namespace flexnav {
namespace {

constexpr double kPeriod_s = 0.01;

// A sensor lying still, its z axis up, in the Earth's field (50 uT, 65 deg dip, north = +y).
ImuSample stillSample(double g_scale = 1.0) {
  ImuSample s;
  s.accel_mps2 = {0.0, 0.0, g_scale * kStandardGravity_mps2};
  s.mag_uT = 50.0 * Eigen::Vector3d(0.0, std::cos(65.0 * kDegToRad), -std::sin(65.0 * kDegToRad));
  return s;
}

// `seconds` of the same sample for every sensor, each believed to be at `believed`.
void feed(ChainHealth& health, const ImuSample& sample, const Eigen::Quaterniond& believed, double seconds,
          size_t sensors = 2) {
  const std::vector<const ImuSample*> row(sensors, &sample);
  const std::vector<Eigen::Quaterniond> orientation(sensors, believed);
  for (double t = 0.0; t < seconds; t += kPeriod_s) health.update(row, orientation, std::vector<bool>(sensors, false), kPeriod_s);
}

TEST(ChainHealth, ARightOrientationAtRestIsTrustedWithItsFloorSigma) {
  ChainHealth health(2);
  feed(health, stillSample(), Eigen::Quaterniond::Identity(), 3.0);
  health.startFrom(true, true);
  EXPECT_EQ(health.doubts(), 0u);
  EXPECT_LT(health.innovation_deg(0), 0.01);
  for (double sigma : health.sensorSigmas_rad(0.01)) EXPECT_NEAR(sigma, 0.01, 1e-9);
}

TEST(ChainHealth, AnOrientationTiltedOffItsGravityIsDoubtedBeyondWhatMotionExplains) {
  ChainHealth health(2);
  feed(health, stillSample(), Eigen::Quaterniond::Identity(), 3.0);
  health.startFrom(true, true);
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(10.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  feed(health, stillSample(), tilted, 5.0);  // five time constants of the innovation's low-pass
  EXPECT_NEAR(health.innovation_deg(0), 10.0, 0.2);
  EXPECT_EQ(health.doubts(), static_cast<unsigned>(kDoubtOrientationOff));
  // Its tangent error: the 9 deg beyond the 1 deg allowance, with the floor beside it.
  EXPECT_NEAR(health.sensorSigmas_rad(0.01)[0], std::hypot(0.01, 9.0 * kDegToRad), 0.005);
}

TEST(ChainHealth, AHeadingOffNorthRaisesTheSigmaUnlessTheFieldIsNotUsed) {
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(20.0 * kDegToRad, Eigen::Vector3d::UnitZ()));
  ChainHealth used(1), unused(1);
  feed(used, stillSample(), turned, 5.0, 1);
  const ImuSample still = stillSample();
  for (double t = 0.0; t < 5.0; t += kPeriod_s)
    unused.update({&still}, {turned}, {true}, kPeriod_s);  // a magnet near: the chain rejects its field
  EXPECT_NEAR(used.innovation_deg(0), 20.0, 0.3);
  EXPECT_LT(used.tilt_deg(0), 0.01);
  EXPECT_EQ(used.doubts(), 0u);  // steel near bends the field as a heading error would: the sigma tells
  EXPECT_NEAR(used.sensorSigmas_rad(0.01)[0], std::hypot(0.01, 19.0 * kDegToRad), 0.01);
  EXPECT_LT(unused.innovation_deg(0), 0.01);
}

TEST(ChainHealth, AFieldStrongerThanTheOtherSensorsIsSteelNearNotAHeadingError) {
  // Three sensors turned 20 deg off north; the middle one reads a field 20 % too strong.
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(20.0 * kDegToRad, Eigen::Vector3d::UnitZ()));
  ImuSample earth = stillSample(), near_steel = stillSample();
  near_steel.mag_uT *= 1.2;
  ChainHealth health(3);
  const std::vector<const ImuSample*> row{&earth, &near_steel, &earth};
  for (double t = 0.0; t < 5.0; t += kPeriod_s) health.update(row, {turned, turned, turned}, {false, false, false}, kPeriod_s);
  EXPECT_NEAR(health.innovation_deg(0), 20.0, 0.3);
  EXPECT_LT(health.innovation_deg(1), 0.01);
  EXPECT_NEAR(health.innovation_deg(2), 20.0, 0.3);
}

TEST(ChainHealth, AGyroscopeAtItsRangesEndIsDoubtedForTheHoldAfterItsLastClip) {
  ChainHealth health(2);
  feed(health, stillSample(), Eigen::Quaterniond::Identity(), 3.0);
  health.startFrom(true, true);
  ImuSample clipped = stillSample();
  clipped.clipped = true;
  feed(health, clipped, Eigen::Quaterniond::Identity(), 0.1);
  EXPECT_EQ(health.doubts(), static_cast<unsigned>(kDoubtGyroClipped));
  feed(health, stillSample(), Eigen::Quaterniond::Identity(), 1.9);
  EXPECT_EQ(health.doubts(), static_cast<unsigned>(kDoubtGyroClipped));  // 2 s hold
  feed(health, stillSample(), Eigen::Quaterniond::Identity(), 0.2);
  EXPECT_EQ(health.doubts(), 0u);
}

TEST(ChainHealth, ACradleWhoseAccelerometersDoNotReadGIsUncalibrated) {
  ChainHealth calibrated(2), off(2), dropped(2);
  feed(calibrated, stillSample(1.005), Eigen::Quaterniond::Identity(), 3.0);
  feed(off, stillSample(1.02), Eigen::Quaterniond::Identity(), 3.0);  // 2 %: an uncalibrated ICM-20948
  calibrated.startFrom(true, true);
  off.startFrom(true, true);
  dropped.startFrom(false, false);  // moved from the start: no cradle reference
  EXPECT_EQ(calibrated.doubts(), 0u);
  EXPECT_EQ(off.doubts(), static_cast<unsigned>(kDoubtUncalibrated));
  EXPECT_EQ(dropped.doubts(), static_cast<unsigned>(kDoubtNoCradle));
}

TEST(ChainHealth, DoubtsReadAsWordsAndAssessmentNeedsNoDoubtAndASmallError) {
  EXPECT_EQ(describeDoubts(0), "");
  EXPECT_EQ(describeDoubts(kDoubtGyroClipped | kDoubtNoCradle, "; "),
            "a gyroscope at its range's end; no cradle reference (the instrument moved from the start)");
  const ChainHealthSettings settings;
  EXPECT_TRUE(assessShape(settings, 0, 4.9).trusted);
  EXPECT_FALSE(assessShape(settings, 0, 5.1).trusted);
  EXPECT_FALSE(assessShape(settings, kDoubtOrientationOff, 1.0).trusted);
  EXPECT_FALSE(unassessedQuality().trusted);
  EXPECT_TRUE(std::isnan(unassessedQuality().tip_error_mm));
}

TEST(ShapeTrust, OverATenthUntrustedBeyondALoopFormingSaysTheRunIsWrong) {
  ShapeTrustSummary s;
  s.shapes = 100;
  s.untrusted = 11;
  s.doubts = kDoubtLoopForming;
  EXPECT_FALSE(untrustedBeyondLoops(s));  // a loop forming explains them
  s.doubts |= kDoubtGyroClipped;
  EXPECT_TRUE(untrustedBeyondLoops(s));
  s.untrusted = 10;  // a tenth, not over it
  EXPECT_FALSE(untrustedBeyondLoops(s));
}

TEST(RawCounts, ACountAtTheInt16EndsIsAClippedReading) {
  RawCounts counts{};
  counts[2] = 16384;  // 1 g
  EXPECT_FALSE(physicalSample(counts, RawScale::icm20948(), 0.0, 0).clipped);
  counts[4] = 32750;  // the simulator's 500 dps full scale
  EXPECT_TRUE(physicalSample(counts, RawScale::icm20948(), 0.0, 0).clipped);
  counts[4] = 0;
  counts[0] = -32768;
  EXPECT_TRUE(physicalSample(counts, RawScale::icm20948(), 0.0, 0).clipped);
}

TEST(ShapeUncertainty, PerSensorSigmasEqualTheConstantOneWhenAllAreTheSame) {
  const std::vector<double> arcs{100.0, 200.0, 300.0}, at{0.0, 150.0, 400.0};
  EXPECT_EQ(shapeUncertainty_mm(arcs, at, 0.02, 0.3), shapeUncertainty_mm(arcs, at, {0.02, 0.02, 0.02}, 0.3));
  // Only the last sensor off by 0.1 rad: the points before its stretch keep the floor.
  const std::vector<double> one_off = shapeUncertainty_mm(arcs, at, {0.02, 0.02, 0.1}, 0.3);
  EXPECT_NEAR(one_off[1], shapeUncertainty_mm(arcs, at, 0.02, 0.3)[1], 1e-12);
  EXPECT_GT(one_off[2], shapeUncertainty_mm(arcs, at, 0.02, 0.3)[2] + 10.0);
}

struct FlagCounts {
  int wrong = 0, wrong_flagged = 0, right = 0, right_flagged = 0;
};

// Every live shape's own error against the truth: over 10 mm somewhere is wrong, under 3 mm everywhere right.
FlagCounts flagsAgainstTruth(const testing::ShapeScenario& s) {
  ShapePipelineSettings live;
  live.every_s = 0.5;
  FlagCounts c;
  for (const TimedShape& shape : reconstructShapes(s.instrument, s.calibrated, s.tracked_base, live)) {
    const ShapeError e = compareWithTruth({shape}, s.truth.centrelines);
    if (e.frames == 0) continue;
    if (e.max_mm > 10.0) ++c.wrong, c.wrong_flagged += shape.quality.trusted ? 0 : 1;
    if (e.max_mm < 3.0) ++c.right, c.right_flagged += shape.quality.trusted ? 0 : 1;
  }
  return c;
}

TEST(ShapeQualityText, SaysTheTipSigmaAndWhyAShapeIsNotTrusted) {
  EXPECT_EQ(describeQuality({true, 3.14, 0}), "tip sigma 3.1 mm");
  EXPECT_EQ(describeQuality({false, 80.4, kDoubtGyroClipped | kDoubtNoCradle}),
            "NOT TRUSTED: tip sigma 80 mm: a gyroscope at its range's end, no cradle reference (the instrument moved "
            "from the start)");
  EXPECT_EQ(describeQuality(unassessedQuality()),
            "NOT TRUSTED: tip sigma unknown: the method has no estimate of its own error");
}

TEST(ShapeQualityOnTheSimulator, AnInsertionTooFastForTheGyroscopesSaysItsShapesAreWrong) {
  // 1.3 m in 17 s: the distal gyroscopes pass 500 dps in the bends (89 mm rms from the truth).
  const testing::ShapeScenario fast = testing::makeShapeScenario(32, 20.0, 1);
  ASSERT_GT(fast.truth.saturated_samples, 1000);
  const FlagCounts c = flagsAgainstTruth(fast);
  EXPECT_GT(c.wrong, 25);
  EXPECT_EQ(c.wrong_flagged, c.wrong);
  ShapePipelineSettings live;
  live.every_s = 0.5;
  const std::string warning = untrustedShapesWarning(reconstructShapes(fast.instrument, fast.calibrated, fast.tracked_base, live));
  EXPECT_NE(warning.find("a gyroscope at its range's end"), std::string::npos) << warning;
}

TEST(ShapeQualityOnTheSimulator, AnInsertionAtAScopesPaceIsTrusted) {
  const testing::ShapeScenario paced = testing::makeShapeScenario(32, 60.0, 7);
  EXPECT_EQ(paced.truth.saturated_samples, 0);
  const FlagCounts c = flagsAgainstTruth(paced);
  EXPECT_GT(c.right, 25);  // the truth every second: 57 shapes, most within 3 mm
  EXPECT_LE(c.right_flagged, c.right / 20);  // at most 5 %
}

TEST(ShapeQualityOnTheSimulator, ALoopGrowingDoubtsTheLiveShapesButNotTheReplayedOnes) {
  // The shape test's loop: a 220 mm stretch pushed 34 mm sideways from 20 s to 29 s.
  const LoopFormation loop{200.0, 420.0, 34.0, 20.0, 29.0, 45.0, 0.5};
  const testing::ShapeScenario s = testing::makeLoopScenario(32, 60.0, 11, loop);
  ShapePipelineSettings live, replay;
  live.every_s = replay.every_s = 0.5;
  replay.look_ahead_s = 10.0;
  int live_doubted = 0, live_doubted_before = 0, replay_doubted = 0;
  for (const TimedShape& shape : reconstructShapes(s.instrument, s.calibrated, s.tracked_base, live)) {
    const bool doubted = shape.quality.doubts & kDoubtLoopForming;
    live_doubted += doubted ? 1 : 0;
    live_doubted_before += doubted && shape.t_s < loop.start_s ? 1 : 0;
  }
  for (const TimedShape& shape : reconstructShapes(s.instrument, s.calibrated, s.tracked_base, replay))
    replay_doubted += (shape.quality.doubts & kDoubtLoopForming) ? 1 : 0;
  EXPECT_GE(live_doubted, 4);  // the loop is seen a few seconds after it starts to grow
  EXPECT_EQ(live_doubted_before, 0);
  EXPECT_EQ(replay_doubted, 0);
}

}  // namespace
}  // namespace flexnav
