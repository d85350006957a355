// The simulator is the fixture every later test stands on: these tests check it is physically
// honest with sensors of no error (MemsSpec::ideal) and reproducible with datasheet errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/units.h"
#include "core/geometry/polyline.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"
#include "tests/core/sim/simulator_checks.h"

using namespace flexnav;
using flexnav::testing::ideal;
using flexnav::testing::wavyPath;
using flexnav::testing::worstGyroIntegrationError_deg;

namespace {

InstrumentConfig smallChain() { return makeUniformChain("test", 600.0, 10.0, 8, 70.0, 20.0); }

struct Insertion {
  InstrumentConfig instrument = smallChain();
  InsertionScenario scenario = makeInsertionScenario(wavyPath(), instrument, 20.0, 30.0);
};

}  // namespace

TEST(Simulator, IntegratedGyroReproducesTruthOrientation) {
  Insertion ins;
  const double rate = 200.0;
  const SimulationResult r = simulateChain(*ins.scenario.motion, ins.instrument, ideal(rate));
  EXPECT_LT(worstGyroIntegrationError_deg(r, 8, rate), 0.05);

  const auto cradle = makeCradleScenario(ins.instrument, 20.0, 30.0, 5);
  const SimulationResult rc = simulateChain(*cradle, ins.instrument, ideal(rate));
  EXPECT_LT(worstGyroIntegrationError_deg(rc, 8, rate), 0.05);
}

TEST(Simulator, StillSensorReadsPlusGOnTheUpAxis) {
  InstrumentConfig instrument = smallChain();  // base at the origin, x along the shaft, z up
  const auto cradle = makeCradleScenario(instrument, 20.0, 30.0, 2);
  const SimulationResult r = simulateChain(*cradle, instrument, ideal(100.0));
  ASSERT_TRUE(cradle->isStill(1.0));
  for (size_t i = 0; i < 8; ++i) {
    const ImuSample& s = r.imu[100 * 8 + i];  // t = 1 s, lying straight in the cradle
    EXPECT_NEAR((s.accel_mps2 - Eigen::Vector3d(0, 0, kStandardGravity_mps2)).norm(), 0.0, 1e-6);
    EXPECT_NEAR(s.gyro_radps.norm(), 0.0, 1e-9);
  }
  // In the insertion scenario the start frame is tilted: gravity in world is still +g up.
  Insertion ins;
  const SimulationResult ri = simulateChain(*ins.scenario.motion, ins.instrument, ideal(100.0));
  for (size_t i = 0; i < 8; ++i) {
    const Eigen::Vector3d f_world = ri.poses[i].sensor_to_world.orientation * ri.imu[i].accel_mps2;
    EXPECT_NEAR((f_world - Eigen::Vector3d(0, 0, kStandardGravity_mps2)).norm(), 0.0, 1e-6);
  }
}

TEST(Simulator, AccelerometerMatchesTheSecondDerivativeOfPosition) {
  Insertion ins;
  const double rate = 200.0;
  const SimulationResult r = simulateChain(*ins.scenario.motion, ins.instrument, ideal(rate));
  const size_t sensors = 8;
  double worst = 0.0, peak = 0.0;
  for (size_t n = 1; (n + 1) * sensors < r.imu.size(); ++n)
    for (size_t i = 0; i < sensors; ++i) {
      const auto& p = [&](size_t k) { return r.poses[k * sensors + i].sensor_to_world.position_mm; };
      const Eigen::Vector3d a_diff = (p(n + 1) - 2.0 * p(n) + p(n - 1)) * rate * rate / kMmPerM;
      const Eigen::Vector3d a_imu = r.poses[n * sensors + i].sensor_to_world.orientation *
                                        r.imu[n * sensors + i].accel_mps2 -
                                    Eigen::Vector3d(0, 0, kStandardGravity_mps2);
      worst = std::max(worst, (a_diff - a_imu).norm());
      peak = std::max(peak, a_imu.norm());
    }
  EXPECT_GT(peak, 0.1);      // m/s^2: the insertion really accelerates the sensors
  EXPECT_LT(worst, 0.01);    // m/s^2
}

TEST(Simulator, MagnetometerSeesTheEarthFieldWithItsDip) {
  Insertion ins;
  const SimulationResult r = simulateChain(*ins.scenario.motion, ins.instrument, ideal(50.0));
  for (size_t k = 0; k < r.imu.size(); k += 97) {
    const Eigen::Quaterniond& q = r.poses[k].sensor_to_world.orientation;
    const Eigen::Vector3d m_world = q * r.imu[k].mag_uT;
    EXPECT_NEAR(r.imu[k].mag_uT.norm(), 50.0, 1e-9);
    EXPECT_NEAR(std::asin(-m_world.z() / m_world.norm()) * kRadToDeg, 65.0, 1e-9);
  }
}

TEST(Simulator, FollowTheLeaderKeepsEverySensorOnThePath) {
  Insertion ins;
  const SimulationResult r = simulateChain(*ins.scenario.motion, ins.instrument, ideal(20.0));
  const Polyline path = ins.scenario.path.knotPositions();
  const Eigen::Vector3d entry = path.front();
  const Eigen::Vector3d entry_tangent = (path[1] - path[0]).normalized();
  double worst = 0.0;
  int inside = 0;
  for (const TruthPose& pose : r.poses) {
    const Eigen::Vector3d p = pose.sensor_to_world.position_mm;
    double d = INFINITY;
    if ((p - entry).dot(entry_tangent) < 0.0) {
      d = ((p - entry) - (p - entry).dot(entry_tangent) * entry_tangent).norm();  // outside, on the line
    } else {
      ++inside;
      d = distanceToPolyline(p, path);
    }
    worst = std::max(worst, d);
  }
  EXPECT_GT(inside, 100);
  EXPECT_LT(worst, 0.01);  // mm: the chords between 1 mm knots cut the curve's corners by less
}

TEST(Simulator, ArcLengthBetweenSensorsStaysFixed) {
  Insertion ins;
  const auto cradle = makeCradleScenario(ins.instrument, 20.0, 30.0, 9);
  for (const InstrumentMotion* motion : {static_cast<const InstrumentMotion*>(ins.scenario.motion.get()),
                                         static_cast<const InstrumentMotion*>(cradle.get())}) {
    const SimulationResult r = simulateChain(*motion, ins.instrument, ideal(20.0));
    ASSERT_GE(r.centrelines.size(), 40u);
    for (const TruthCentreline& c : r.centrelines) {
      Polyline line;
      for (const auto& p : c.points) line.push_back(p.position_mm);
      const std::vector<double> arc = cumulativeArcLength(line);
      EXPECT_NEAR(arc.back(), 600.0, 0.05);
      // Sensors at 20 + 70 k mm: the measured arc between 1 mm samples matches the spacing.
      for (int k = 0; k + 1 < 8; ++k) {
        const double a = arc[20 + 70 * k], b = arc[20 + 70 * (k + 1)];
        EXPECT_NEAR(b - a, 70.0, 0.02);
      }
    }
  }
}

TEST(Simulator, CountsAndReproducibility) {
  Insertion ins;
  SimulationSettings s;
  s.rate_hz = 50.0;
  s.seed = 11;
  const SimulationResult a = simulateChain(*ins.scenario.motion, ins.instrument, s);
  const SimulationResult b = simulateChain(*ins.scenario.motion, ins.instrument, s);
  s.seed = 12;
  const SimulationResult c = simulateChain(*ins.scenario.motion, ins.instrument, s);
  EXPECT_EQ(a.sample_times, 20 * 50 + 1);
  EXPECT_EQ(a.imu.size(), static_cast<size_t>(a.sample_times) * 8);
  EXPECT_EQ(a.base_poses.size(), static_cast<size_t>(a.sample_times));
  EXPECT_EQ(a.centrelines.size(), 41u);
  EXPECT_EQ(a.sensor_errors.size(), 8u);
  EXPECT_EQ(a.imu[500].gyro_radps, b.imu[500].gyro_radps);
  EXPECT_NE(a.imu[500].gyro_radps, c.imu[500].gyro_radps);
  EXPECT_EQ(a.saturated_samples, 0);
}

TEST(Simulator, MountingRotationRotatesEveryReading) {
  Insertion straight, mounted;
  const Eigen::Quaterniond mount(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.5, 1.0).normalized()));
  for (auto& s : mounted.instrument.sensors) s.sensor_to_segment = mount;
  const SimulationResult a = simulateChain(*straight.scenario.motion, straight.instrument, ideal(50.0));
  const SimulationResult b = simulateChain(*mounted.scenario.motion, mounted.instrument, ideal(50.0));
  for (size_t k = 0; k < a.imu.size(); k += 37) {
    EXPECT_LT((mount.conjugate() * a.imu[k].gyro_radps - b.imu[k].gyro_radps).norm(), 1e-9);
    EXPECT_LT((mount.conjugate() * a.imu[k].accel_mps2 - b.imu[k].accel_mps2).norm(), 1e-6);
    EXPECT_LT((mount.conjugate() * a.imu[k].mag_uT - b.imu[k].mag_uT).norm(), 1e-9);
    EXPECT_LT((a.poses[k].sensor_to_world.orientation * mount).angularDistance(b.poses[k].sensor_to_world.orientation), 1e-9);
  }
}
