// Each sensor's field account (core/orientation/field_account.h): a magnet on the sensor, a
// saturated, vanished or dead magnetometer are each named, with the share of the run that had no
// heading from the field; meanwhile the orientation stays finite, within degrees of the truth.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/units.h"
#include "core/orientation/chain_orientation.h"
#include "core/orientation/field_account.h"
#include "core/orientation/field_report.h"
#include "core/sim/sensor_rotation.h"
#include "tests/core/orientation/broken_magnetometer.h"
#include "tests/core/orientation/slow_rotation_suite.h"

using namespace flexnav;

namespace {

struct AccountedRun {
  FieldAccount account;
  double worst_deg = 0.0;  // from 3 s on
  bool finite = true;
};

SensorRecording rollWithNoise(size_t suite_case, std::uint64_t seed = 7) {
  const SensorRotationCase c = slowRotationSuite()[suite_case];
  return simulateSensorRotation(c, flexnav::testing::suiteStart(), 100.0, flexnav::testing::datasheetNoiseAndBias(), seed);
}

double angleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a * b.conjugate()).angle() * kRadToDeg;
}

AccountedRun accountedRun(const SensorRecording& r) {
  AccountedRun run;
  const std::vector<Eigen::Quaterniond> q = ahrsOrientations(r.samples, {}, &run.account);
  for (size_t i = 0; i < q.size(); ++i) {
    run.finite = run.finite && q[i].coeffs().allFinite();
    if (r.samples[i].t_s >= 3.0) run.worst_deg = std::max(run.worst_deg, angleDeg(q[i], r.truth[i]));
  }
  return run;
}

// The rolls of the slow-rotation suite (+-34 deg, 37 s period, after 5 s still): 79 s.
constexpr double kRun_s = 79.0;
constexpr double kBrokenShare = (kRun_s - 10.0) / kRun_s;  // broken from 10 s on

}  // namespace

TEST(FieldAccount, AHealthyMagnetometerGivesTheHeadingThroughout) {
  for (size_t suite_case : {3u, 8u}) {
    const AccountedRun run = accountedRun(rollWithNoise(suite_case));
    EXPECT_NEAR(run.account.total_s(), kRun_s, 0.02);
    EXPECT_EQ(run.account.withoutHeadingShare(), 0.0) << slowRotationSuite()[suite_case].name;
    EXPECT_EQ(fieldVerdict(run.account), "ok");
    EXPECT_EQ(fieldWarning("sensor 3", run.account), "");
  }
}

TEST(FieldAccount, EachBrokenMagnetometerIsNamedAndTheHeadingComesFromTheGyroAndAccelerometer) {
  struct Case {
    std::string kind, verdict;
    FieldUse use;
    double without_heading, named_at_least;  // shares of the run
  };
  // Broken from 10 s on: no heading from then on, at once (the magnet and the saturated axes
  // change the field's strength: disturbed, until a turn tells more), except for the repeated
  // reading, which the AHRS takes for the heading until its rotation test fires at 20 s (the
  // roll turns slower than any bias could for its repeat test, and back before 10 deg).
  const std::vector<Case> cases = {{"magnet 200 uT", "follows_sensor", FieldUse::kFollowsSensor, kBrokenShare, 0.85},
                                   {"saturated", "saturated", FieldUse::kSaturated, kBrokenShare, 0.79},
                                   {"vanished", "none", FieldUse::kNone, kBrokenShare, kBrokenShare - 0.01},
                                   {"stuck", "dead", FieldUse::kDead, (kRun_s - 20.0) / kRun_s, 0.74}};
  for (size_t suite_case : {3u, 8u}) {
    for (const Case& c : cases) {
      SensorRecording r = rollWithNoise(suite_case);
      flexnav::testing::breakMagnetometer(r.samples, c.kind);
      const AccountedRun run = accountedRun(r);
      const std::string what = c.kind + ", " + slowRotationSuite()[suite_case].name;
      EXPECT_EQ(fieldVerdict(run.account), c.verdict) << what;
      // Measured: 0.873 (0.746 and 0.747 stuck); named 0.861 and 0.863, 0.799 and 0.800, 0.873, 0.746 and 0.747.
      EXPECT_NEAR(run.account.withoutHeadingShare(), c.without_heading, 0.01) << what;
      EXPECT_GE(run.account.share(c.use), c.named_at_least) << what;
      EXPECT_TRUE(run.finite) << what;
      EXPECT_LT(run.worst_deg, 5.0) << what;  // measured 2.3 to 3.9 deg
    }
  }
}

namespace {

const Eigen::Vector3d kEarth_uT(0.0, 20.0, -45.0);  // ENU, a mid-latitude field

// Noise-free readings of a sensor turning about its x, y and z axes in turn, 10 s each at
// 6 deg/s, `rounds` times, with `magnet` fixed to the sensor.
std::vector<ImuSample> turnsAboutEveryAxis(int rounds, const Eigen::Vector3d& magnet) {
  std::vector<ImuSample> samples;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // sensor to world
  const double period = 0.01, rate = 6.0 * kDegToRad;
  for (int i = 0; i < rounds * 3000; ++i) {
    const Eigen::Vector3d w = rate * Eigen::Vector3d::Unit(i / 1000 % 3);
    q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(rate * period, w.normalized()))).normalized();
    samples.push_back({i * period, 0, q.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81), w, q.conjugate() * kEarth_uT + magnet});
  }
  return samples;
}

}  // namespace

TEST(FieldAccount, AnOffsetOnTheSensorIsFoundAndTakenOut) {
  const Eigen::Vector3d magnet(30.0, -20.0, 25.0);  // uT, about the Earth's field
  FieldAccount account;
  ahrsOrientations(turnsAboutEveryAxis(6, magnet), {}, &account);
  // Measured: the offset in use for 69 % of the 180 s; no heading for 30 % (until the turns
  // spanned every axis, then while the field less the offset, stronger than the one learnt with
  // the magnet, was taken for a disturbance), so the warning is given too.
  EXPECT_EQ(fieldVerdict(account), "offset_found");
  EXPECT_NEAR(account.share(FieldUse::kWorldOffset), 0.69, 0.02);
  EXPECT_NEAR(account.withoutHeadingShare(), 0.30, 0.02);
  EXPECT_LT((account.offset_uT() - magnet).norm(), 0.1) << account.offset_uT().transpose();  // noise-free
  EXPECT_NE(fieldWarning("", account).find("turns with the sensor"), std::string::npos) << fieldWarning("", account);
}

TEST(FieldAccount, TheChainSaysWhyItWithheldAField) {
  // Five sensors on the horizontal roll; sensor 2's magnetometer dies at 10 s, steel tilts the
  // field at sensor 4 by 20 deg throughout (fixed in the world: its own AHRS takes it as normal).
  std::vector<SensorRecording> chain;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) chain.push_back(rollWithNoise(3, seed));
  flexnav::testing::breakMagnetometer(chain[2].samples, "stuck");
  const Eigen::Quaterniond steel(Eigen::AngleAxisd(20.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  for (size_t i = 0; i < chain[4].samples.size(); ++i)
    chain[4].samples[i].mag_uT = chain[4].truth[i].conjugate() * steel * chain[4].truth[i] * chain[4].samples[i].mag_uT;
  ChainOrientation orientation(chain.size());
  std::vector<double> worst_deg(chain.size(), 0.0);
  bool finite = true;
  for (size_t n = 0; n < chain.front().samples.size(); ++n) {
    std::vector<const ImuSample*> row;
    for (const SensorRecording& r : chain) row.push_back(&r.samples[n]);
    orientation.update(row, 0.01);
    for (size_t i = 0; i < chain.size() && row[0]->t_s >= 3.0; ++i)
      worst_deg[i] = std::max(worst_deg[i], angleDeg(orientation.orientation(i), chain[i].truth[n]));
    for (size_t i = 0; i < chain.size(); ++i) finite = finite && orientation.orientation(i).coeffs().allFinite();
  }
  const std::vector<FieldAccount>& accounts = orientation.fieldAccounts();
  // Measured: sensor 2 without a heading for 84.7 % of the run (the chain withholds its repeated
  // reading once the sensor has turned it 3 deg off the others' heading; its own test, a 10 deg
  // turn, comes later: dead for most of it), sensor 4 for all of it.
  EXPECT_EQ(fieldVerdict(accounts[2]), "dead");
  EXPECT_NEAR(accounts[2].withoutHeadingShare(), 0.847, 0.02);
  EXPECT_GT(accounts[2].share(FieldUse::kDead), 0.67);
  EXPECT_EQ(fieldVerdict(accounts[4]), "disagrees");
  EXPECT_GT(accounts[4].share(FieldUse::kDisagrees), 0.99);
  EXPECT_EQ(fieldWarning("sensor 4", accounts[4]),
            "warning: sensor 4: magnetometer reads a field unlike the rest of the chain's (a magnet or steel near it, or the sensor's own heading off?): heading from gyro and accelerometer only for 100 % of the run\n");
  for (size_t i : {0u, 1u, 3u}) {
    EXPECT_EQ(fieldVerdict(accounts[i]), "ok") << i;
    EXPECT_EQ(accounts[i].withoutHeadingShare(), 0.0) << i;
    EXPECT_LT(worst_deg[i], 2.0) << i;  // measured 0.96 to 1.33 deg
  }
  // Measured 3.25 and 8.36 deg: the gyro's 0.3 deg/s bias about the vertical, which without a
  // field no rest can learn.
  EXPECT_LT(worst_deg[2], 5.0);
  EXPECT_LT(worst_deg[4], 10.0);
  EXPECT_TRUE(finite);
}
