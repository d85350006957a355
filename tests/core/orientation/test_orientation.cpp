#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/common/units.h"
#include "core/orientation/ahrs.h"
#include "core/orientation/orientation_error.h"
#include "core/orientation/orientation_paper.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"

using namespace flexnav;

namespace {
Eigen::Quaterniond about(const Eigen::Vector3d& axis, double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDegToRad, axis.normalized()));
}

// The straight demo-like chain turning in its calibration fixture, sensors without errors but
// the gyro bias, at 100 Hz: a sensor whose truth is known at every sample.
struct Tumbling {
  InstrumentConfig chain = makeUniformChain("c", 200.0, 10.0, 1, 10.0, 100.0);
  std::unique_ptr<CalibrationTumbleMotion> motion = makeCalibrationScenario(chain, 60.0, 3);
  SimulationResult run(const Eigen::Vector3d& gyro_bias) const {
    SimulationSettings s;
    s.mems = MemsSpec::ideal();
    SimulationResult r = simulateChain(*motion, chain, s);
    for (auto& sample : r.imu) sample.gyro_radps += gyro_bias;
    return r;
  }
};
}  // namespace

TEST(OrientationError, SplitsHeadingFromInclination) {
  const Eigen::Quaterniond ref = about({0.3, -1, 0.2}, 40);
  const auto rms = [&](const Eigen::Quaterniond& estimate) {
    return orientationErrorRms({estimate}, {ref}, {true});
  };
  const OrientationErrorRms heading = rms(about({0, 0, 1}, 10) * ref);  // earth-frame yaw error
  EXPECT_NEAR(heading.total_deg, 10.0, 1e-9);
  EXPECT_NEAR(heading.heading_deg, 10.0, 1e-9);
  EXPECT_NEAR(heading.inclination_deg, 0.0, 1e-6);
  const OrientationErrorRms tilt = rms(about({1, 0, 0}, 5) * ref);
  EXPECT_NEAR(tilt.inclination_deg, 5.0, 1e-9);
  EXPECT_NEAR(tilt.heading_deg, 0.0, 1e-6);
  EXPECT_THROW(orientationErrorRms({ref}, {ref}, {false}), std::invalid_argument);
  EXPECT_THROW(orientationErrorRms({ref, ref}, {ref}, {true}), std::invalid_argument);
}

TEST(PaperOrientation, Eq3MatchesExactIntegrationForSmallSteps) {
  // Eq. 3's product of elementary rotations is exact about one axis and first-order otherwise.
  const Eigen::Vector3d w(0.8, -0.3, 0.5);  // rad/s
  Eigen::Matrix3d o = Eigen::Matrix3d::Identity();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 1000; ++i) {  // 10 s at 100 Hz
    o = paperStep(o, w, 0.01);
    q = integrateRate(q, w, 0.01);
  }
  EXPECT_LT(Eigen::Quaterniond(o).angularDistance(q) * kRadToDeg, 0.5);
  EXPECT_NEAR(q.angularDistance(Eigen::Quaterniond::Identity()), std::fmod(w.norm() * 10.0, 2 * kPi) > kPi
                  ? 2 * kPi - std::fmod(w.norm() * 10.0, 2 * kPi) : std::fmod(w.norm() * 10.0, 2 * kPi), 1e-9);
  const Eigen::Matrix3d about_z = paperStep(Eigen::Matrix3d::Identity(), {0, 0, 1.0}, 0.5);
  EXPECT_LT(Eigen::Quaterniond(about_z).angularDistance(about({0, 0, 1}, 0.5 * kRadToDeg)), 1e-12);
}

TEST(PaperOrientation, AlignsToEnuFromGravityAndField) {
  const Eigen::Quaterniond truth = about({0.2, 0.5, -1}, 70);
  const Eigen::Vector3d up(0, 0, 9.81), field(0, 16, -40);  // 68 deg dip
  const Eigen::Quaterniond q = alignToEnu(truth.conjugate() * up, truth.conjugate() * field);
  EXPECT_LT(q.angularDistance(truth), 1e-9);
}

TEST(Ahrs, TracksATumblingSensorAndLearnsTheGyroBias) {
  const Tumbling t;
  const Eigen::Vector3d bias(0.02, -0.015, 0.01);  // rad/s, about 1 deg/s
  const SimulationResult r = t.run(bias);
  Ahrs ahrs;
  std::vector<Eigen::Quaterniond> estimate, truth;
  std::vector<bool> counts;
  for (size_t i = 0; i < r.imu.size(); ++i) {
    ahrs.update(r.imu[i].gyro_radps, r.imu[i].accel_mps2, r.imu[i].mag_uT, 0.01);
    estimate.push_back(ahrs.orientation());
    truth.push_back(r.poses[i].sensor_to_world.orientation);
    counts.push_back(r.imu[i].t_s > 10.0);
  }
  // Turns of up to 180 deg in 1.5 s at 100 Hz: the rectangular integration of instantaneous
  // simulated rates, the 2.5 ms gyro delay compensation (the simulator has none) and the 3 s
  // inclination filter leave about 0.72 deg; 1.14 since a rest also needs the fields not to turn
  // (its low-passes settle first, so each 2 s hold teaches the bias for a shorter time).
  const OrientationErrorRms e = orientationErrorRms(estimate, truth, counts);
  EXPECT_LT(e.total_deg, 1.25);
  EXPECT_LT((ahrs.gyroBias() - bias).norm(), 0.001);  // 0.0005: learnt during the 2 s holds
  // Gyro integration alone with that bias drifts by tens of degrees.
  const auto paper = paperOrientation(r.imu, 100);
  EXPECT_GT(orientationErrorRms(paper, truth, counts).total_deg, 10.0);
}

TEST(Ahrs, HoldsHeadingThroughAMagneticDisturbance) {
  const Tumbling t;
  SimulationResult r = t.run(Eigen::Vector3d::Zero());
  // A magnet near the sensor from 20 s to 35 s: 60 uT more field along a fixed world direction.
  for (size_t i = 0; i < r.imu.size(); ++i)
    if (r.imu[i].t_s > 20.0 && r.imu[i].t_s < 35.0)
      r.imu[i].mag_uT += r.poses[i].sensor_to_world.orientation.conjugate() * Eigen::Vector3d(60, 0, 0);
  Ahrs ahrs;
  std::vector<Eigen::Quaterniond> estimate, truth;
  std::vector<bool> during;
  bool flagged = false;
  for (size_t i = 0; i < r.imu.size(); ++i) {
    ahrs.update(r.imu[i].gyro_radps, r.imu[i].accel_mps2, r.imu[i].mag_uT, 0.01);
    flagged |= ahrs.magneticDisturbance();
    estimate.push_back(ahrs.orientation());
    truth.push_back(r.poses[i].sensor_to_world.orientation);
    during.push_back(r.imu[i].t_s > 20.0 && r.imu[i].t_s < 40.0);
  }
  EXPECT_TRUE(flagged);
  EXPECT_LT(orientationErrorRms(estimate, truth, during).heading_deg, 0.5);  // measured 0.18
}

TEST(OrientationError, TheMeanOverTrialsWeighsEachTrialTheSameAndSumsTheSamples) {
  OrientationErrorRms a, b;
  a.total_deg = 2.0, a.heading_deg = 1.5, a.inclination_deg = 0.5, a.samples = 100;
  b.total_deg = 4.0, b.heading_deg = 3.5, b.inclination_deg = 1.5, b.samples = 300;
  const OrientationErrorRms mean = meanOrientationError({a, b});
  EXPECT_NEAR(mean.total_deg, 3.0, 1e-12);
  EXPECT_NEAR(mean.heading_deg, 2.5, 1e-12);
  EXPECT_NEAR(mean.inclination_deg, 1.0, 1e-12);
  EXPECT_EQ(mean.samples, 400);
  EXPECT_EQ(meanOrientationError({}).samples, 0);
}

TEST(Ahrs, ASeriesGetsOneOrientationPerSampleAsOneFilterFedInTurn) {
  const Tumbling t;
  const SimulationResult r = t.run(Eigen::Vector3d::Zero());
  const std::vector<Eigen::Quaterniond> series = ahrsOrientations(r.imu);
  ASSERT_EQ(series.size(), r.imu.size());
  Ahrs ahrs;
  std::vector<Eigen::Quaterniond> truth;
  std::vector<bool> counts;
  for (size_t i = 0; i < r.imu.size(); ++i) {
    ahrs.update(r.imu[i].gyro_radps, r.imu[i].accel_mps2, r.imu[i].mag_uT, samplePeriod_s(r.imu, i));
    EXPECT_EQ(series[i].coeffs(), ahrs.orientation().coeffs()) << i;
    truth.push_back(r.poses[i].sensor_to_world.orientation);
    counts.push_back(r.imu[i].t_s > 10.0);
  }
  EXPECT_LT(orientationErrorRms(series, truth, counts).total_deg, 1.25);  // as TracksATumblingSensor...
}
