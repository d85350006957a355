// The replay smoother (core/orientation/orientation_smoother.h): the forward and backward AHRS
// runs blended so that the accelerometer low-pass's lag cancels; the heading the forward run's.
// On the simulated cases (known truth) and on a BROAD excerpt cut in motion.
#include <gtest/gtest.h>

#include <cmath>

#include "core/orientation/ahrs.h"
#include "core/orientation/chain_orientation.h"
#include "core/orientation/orientation_error.h"
#include "core/orientation/orientation_smoother.h"
#include "core/sim/ahrs_test_cases.h"
#include "io/files/orientation_csv.h"

using namespace flexnav;

namespace {

struct Pair {
  OrientationErrorRms live, smoothed;
};

Pair scoreBoth(const OrientationTrial& t) {
  return {orientationErrorRms(ahrsOrientations(t.samples), t.reference, t.counts),
          orientationErrorRms(smoothedOrientations(t.samples), t.reference, t.counts)};
}

}  // namespace

TEST(OrientationSmoother, EachRunWeighsAsItSettlesAndAClipRestartsIt) {
  EXPECT_DOUBLE_EQ(backwardShare(0.0, 100.0, 3.0), 1.0);  // the forward run has just begun
  EXPECT_DOUBLE_EQ(backwardShare(100.0, 0.0, 3.0), 0.0);
  EXPECT_NEAR(backwardShare(50.0, 50.0, 3.0), 0.5, 1e-6);
  EXPECT_NEAR(backwardShare(3.0, 97.0, 3.0), 1.0 / (2.0 - std::exp(-1.0)), 1e-6);
  EXPECT_DOUBLE_EQ(backwardShare(0.0, 0.0, 3.0), 0.0);  // neither has run: the forward run, as live
  std::vector<ImuSample> samples(8);
  for (size_t i = 0; i < samples.size(); ++i) samples[i].t_s = 10.0 + i;
  samples[3].clipped = true;  // each run then waits 2 s (the recovery) before it counts again
  EXPECT_EQ(forwardRunSettling_s(samples, 2.0), (std::vector<double>{0, 1, 2, 0, 0, 0, 1, 2}));
  EXPECT_EQ(backwardRunSettling_s(samples, 2.0), (std::vector<double>{1, 0, 0, 0, 3, 2, 1, 0}));
}

TEST(OrientationSmoother, TakesTheInclinationsLagOutOnEverySimulatedCaseAndKeepsTheHeading) {
  double live = 0.0, smoothed = 0.0;
  for (const AhrsTestCase& c : ahrsTestCases()) {
    const Pair p = scoreBoth(c.trial);
    EXPECT_LT(p.smoothed.inclination_deg, p.live.inclination_deg) << c.trial.name;  // e.g. 0.398 -> 0.240 with the magnet on it
    EXPECT_NEAR(p.smoothed.heading_deg, p.live.heading_deg, 0.005) << c.trial.name;
    live += p.live.inclination_deg;
    smoothed += p.smoothed.inclination_deg;
  }
  EXPECT_LT(smoothed, 0.75 * live);  // measured 1.07 against 1.64 deg summed over the ten
}

TEST(OrientationSmoother, ARecordingCutInMotionGainsToo) {
  const std::string path = std::string(FLEXNAV_SOURCE_DIR) + "/tests/data/broad/28_disturbed_stationary_magnet_A.csv";
  const CsvTable table = CsvTable::read(path);
  OrientationTrial t{"28", readNineAxis(table), {}, {}};
  const OrientationReference ref = readOrientationReference(table);
  t.reference = ref.orientation;
  t.counts = ref.counts;
  const Pair p = scoreBoth(t);
  // The backward run starts where the forward one ended (1.27 deg when it started afresh there).
  EXPECT_LT(p.smoothed.inclination_deg, p.live.inclination_deg);  // measured 0.415 -> 0.377
  EXPECT_NEAR(p.smoothed.heading_deg, p.live.heading_deg, 0.01);
}

TEST(OrientationSmoother, ShortAndFieldlessSeriesGiveOneFiniteOrientationPerSample) {
  std::vector<ImuSample> samples;
  EXPECT_TRUE(smoothedOrientations(samples).empty());
  for (int i = 0; i < 300; ++i) {
    ImuSample s;
    s.t_s = 0.01 * i;
    s.gyro_radps = {0.0, 0.0, 0.5};
    s.accel_mps2 = {0.0, 0.0, 9.81};
    s.mag_uT = Eigen::Vector3d::Zero();  // a dead magnetometer
    samples.push_back(s);
    const std::vector<Eigen::Quaterniond> q = smoothedOrientations(samples);
    ASSERT_EQ(q.size(), samples.size());
    for (const Eigen::Quaterniond& o : q) ASSERT_TRUE(o.coeffs().allFinite());
  }
}

TEST(OrientationSmoother, TheChainTakesAReplaysUpsAndKeepsItsHeading) {
  ChainOrientation chain(2);
  EXPECT_THROW(chain.takeUpsFrom({{}}), std::invalid_argument);  // one series per sensor
  const Eigen::Vector3d tilted = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
  chain.takeUpsFrom({{tilted, tilted}, {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()}});
  ImuSample s;
  s.accel_mps2 = {0.0, 0.0, 9.81};
  s.mag_uT = {0.0, 20.0, -40.0};  // level, heading north
  const std::vector<const ImuSample*> row{&s, &s};
  for (int k = 0; k < 3; ++k) {
    chain.update(row, 0.01);
    const Eigen::Quaterniond q = chain.orientation(0);
    const Eigen::Vector3d north = q * Eigen::Vector3d::UnitY();
    EXPECT_NEAR(std::atan2(north.x(), north.y()), 0.0, 1e-3) << k;  // the heading is the chain's
    if (k < 2) EXPECT_NEAR((q.conjugate() * Eigen::Vector3d::UnitZ() - tilted).norm(), 0.0, 1e-9) << k;
    else EXPECT_NEAR((q.conjugate() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-6);  // past the ups: the chain's own
    EXPECT_NEAR((chain.orientation(1).conjugate() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-6);
  }
}
