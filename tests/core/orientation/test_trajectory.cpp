#include <gtest/gtest.h>

#include <cmath>

#include "core/orientation/trajectory.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"

using namespace flexnav;

namespace {
// One sensor near the tip of a short instrument pushed along a wavy path (push, pause,
// pull-back cycles after a 3 s still start), at 200 Hz.
struct Pushed {
  InstrumentConfig scope = makeUniformChain("t", 600.0, 10.0, 1, 10.0, 20.0);
  InsertionScenario scenario = [this] {
    Polyline p;
    for (double u = 0.0; u <= 800.0; u += 1.0) p.emplace_back(u, 60.0 * std::sin(u / 80.0), 30.0 * std::sin(u / 120.0));
    return makeInsertionScenario(p, scope, 20.0, 30.0);
  }();
  SimulationResult run(const MemsSpec& mems) const {
    SimulationSettings s;
    s.rate_hz = 200.0;
    s.mems = mems;
    return simulateChain(*scenario.motion, scope, s);
  }
};

// Position error at the end, the truth expressed in the sensor's start frame.
double finalError_mm(const SimulationResult& r, TrajectoryMethod method) {
  const auto points = integrateTrajectory(r.imu, method, 400);  // the 2 s still start
  const Pose& start = r.poses.front().sensor_to_world;
  const Eigen::Vector3d truth = start.orientation.conjugate() * (r.poses.back().sensor_to_world.position_mm - start.position_mm);
  return (points.back().position_mm - truth).norm();
}
}  // namespace

TEST(Trajectory, EquationsFollowAnIdealSensorWithExactGyroIntegration) {
  const Pushed p;
  const SimulationResult r = p.run(MemsSpec::ideal());
  const double exact = finalError_mm(r, TrajectoryMethod::kExactGyro);
  const double paper = finalError_mm(r, TrajectoryMethod::kPaper);
  RecordProperty("ideal_exact_mm", std::to_string(exact));
  RecordProperty("ideal_paper_mm", std::to_string(paper));
  // Even error-free sensors: the rectangular rule at 200 Hz, doubly integrated over 17 s of
  // motion, leaves 0.14 m (exact gyro) and eq. 3's product of elementary rotations twice that.
  EXPECT_LT(exact, 200.0);
  EXPECT_GT(paper, 1.5 * exact);
}

TEST(Trajectory, MemsErrorsDriftAndZeroVelocityUpdatesHelp) {
  const Pushed p;
  const SimulationResult r = p.run(MemsSpec::icm20948());
  const double paper = finalError_mm(r, TrajectoryMethod::kPaper);
  const double zupt = finalError_mm(r, TrajectoryMethod::kZeroVelocityUpdates);
  RecordProperty("paper_mm", std::to_string(paper));
  RecordProperty("zupt_mm", std::to_string(zupt));
  // ICM-20948-class errors: hundreds of metres in 20 s by the paper's equations, tens of metres
  // with the AHRS and zero-velocity updates: why the shape must come from orientations.
  EXPECT_GT(paper, 100000.0);
  EXPECT_LT(zupt, 0.2 * paper);
  EXPECT_THROW(integrateTrajectory({r.imu.front()}, TrajectoryMethod::kPaper, 1), std::invalid_argument);
}

TEST(Trajectory, TheEndDistanceIsTheLastPositionsDistanceFromTheFirst) {
  const std::vector<TrajectoryPoint> points = {{0.0, {10.0, 0.0, 0.0}, true},
                                               {0.5, {40.0, 5.0, 0.0}, false},
                                               {1.0, {13.0, 4.0, 12.0}, true}};
  EXPECT_NEAR(endDistance_mm(points), 13.0, 1e-12);  // (3, 4, 12) from the start
  EXPECT_EQ(endDistance_mm({}), 0.0);
}
