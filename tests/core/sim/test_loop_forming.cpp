// The loop-forming insertion (core/sim/loop_forming_insertion.h) is validated as the other
// motions are: error-free sensors integrated against the truth, the shaft inextensible along the
// current path, the colon beyond the loop staying put, and the tip lagging the handle by the
// length the path gained.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/units.h"
#include "core/geometry/polyline.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/moving_lumen.h"
#include "core/sim/scenarios.h"
#include "tests/core/sim/simulator_checks.h"

using namespace flexnav;
using flexnav::testing::ideal;
using flexnav::testing::wavyPath;

namespace {

struct LoopInsertion {
  InstrumentConfig instrument = makeUniformChain("test", 600.0, 10.0, 8, 70.0, 20.0);
  InsertionScenario insertion = makeInsertionScenario(wavyPath(), instrument, 20.0, 30.0);
  LoopFormation loop{40.0, 200.0, 40.0, 10.0, 14.0, 17.0, 0.5};
  std::unique_ptr<LoopFormingInsertionMotion> motion = makeLoopFormingInsertionScenario(insertion, instrument, 20.0, loop);
};

}  // namespace

TEST(LoopFormingInsertion, IntegratedSensorsReproduceTheTruth) {
  LoopInsertion l;
  const double rate = 200.0;
  const SimulationResult r = simulateChain(*l.motion, l.instrument, ideal(rate));
  EXPECT_LT(flexnav::testing::worstGyroIntegrationError_deg(r, 8, rate), 0.05);
  EXPECT_LT(flexnav::testing::worstDoubleIntegrationError_mm(r, 8, rate, 2.0), 0.2);
}

TEST(LoopFormingInsertion, TheShaftStaysInextensibleAlongTheCurrentPath) {
  LoopInsertion l;
  const SimulationResult r = simulateChain(*l.motion, l.instrument, ideal(20.0));
  ASSERT_EQ(r.centrelines.size(), 41u);
  for (const TruthCentreline& c : r.centrelines) {
    Polyline line;
    for (const auto& p : c.points) line.push_back(p.position_mm);
    const std::vector<double> arc = cumulativeArcLength(line);
    EXPECT_NEAR(arc.back(), 600.0, 0.05) << "t = " << c.t_s;
    for (int k = 0; k + 1 < 8; ++k) EXPECT_NEAR(arc[20 + 70 * (k + 1)] - arc[20 + 70 * k], 70.0, 0.02);
  }
  // Each frame's x axis is the centreline's direction there.
  for (double t : {9.0, 12.0, 14.0, 16.0}) {
    const std::vector<Pose> frames = l.motion->segmentFrames(t, {299.5, 300.0, 300.5});
    const Eigen::Vector3d along = (frames[2].position_mm - frames[0].position_mm).normalized();
    EXPECT_GT(along.dot(frames[1].orientation * Eigen::Vector3d::UnitX()), 1.0 - 1e-6) << "t = " << t;
  }
}

TEST(LoopFormingInsertion, TheColonBeyondTheLoopStaysWhereItWasAndTheTipLags) {
  LoopInsertion l;
  const CurvatureCurve& before = l.insertion.path.curve;
  ASSERT_GT(l.motion->shaftDepth_mm(l.loop.start_s), l.loop.to_mm);  // the tip is beyond the loop as it forms
  EXPECT_DOUBLE_EQ(l.motion->extraLength_mm(5.0), 0.0);
  const double peak_extra = l.motion->extraLength_mm(l.loop.peak_s);
  EXPECT_GT(peak_extra, 10.0);
  EXPECT_LT(peak_extra, 2.0 * l.loop.bulge_mm);
  EXPECT_DOUBLE_EQ(l.motion->bulge_mm(l.loop.relaxed_s), 0.5 * l.loop.bulge_mm);
  for (double t : {5.0, 11.0, 13.0, 14.0, 16.0, 19.0}) {
    const Pose tip = l.motion->segmentFrames(t, {600.0}).front();
    const double arc = l.motion->tipPathArc_mm(t);
    EXPECT_LT((tip.position_mm - before.frameAt(arc).position_mm).norm(), 1e-6) << "t = " << t;
    EXPECT_NEAR(arc, l.motion->shaftDepth_mm(t) - l.motion->extraLength_mm(t), 1e-9);
    const double lag = l.motion->extraLength_mm(t) - l.motion->extraLength_mm(l.loop.start_s);
    EXPECT_NEAR(l.motion->tipLag_mm(t), lag, 1e-9);
    // Proximal of the loop nothing moved.
    const Pose proximal = l.motion->segmentFrames(t, {600.0 - l.motion->shaftDepth_mm(t) + 30.0}).front();
    EXPECT_LT((proximal.position_mm - before.frameAt(30.0).position_mm).norm(), 1e-6);
  }
  // Paradoxical motion: while the handle holds, the growing loop pulls the tip back.
  int held = 0;
  for (double t = l.loop.start_s; t + 0.1 < l.loop.peak_s; t += 0.1) {
    if (l.motion->shaftDepth_mm(t) != l.motion->shaftDepth_mm(t + 0.1)) continue;
    ++held;
    EXPECT_LT(l.motion->tipPathArc_mm(t + 0.1), l.motion->tipPathArc_mm(t) - 0.1) << "t = " << t;
  }
  EXPECT_GT(held, 5);
}

namespace {

constexpr double kWallRadius_mm = 12.0;

// A colon's wall: a tube around the path, a ring of 16 points every 2 mm.
std::vector<Eigen::Vector3f> tubeAround(const CurvatureCurve& path) {
  std::vector<Eigen::Vector3f> wall;
  for (double arc = 0.0; arc <= path.length_mm(); arc += 2.0) {
    const Pose frame = path.frameAt(arc);
    for (int k = 0; k < 16; ++k) {
      const double angle = 2.0 * kPi * k / 16.0;
      const Eigen::Vector3d across(0.0, kWallRadius_mm * std::cos(angle), kWallRadius_mm * std::sin(angle));
      wall.push_back((frame.position_mm + frame.orientation * across).cast<float>());
    }
  }
  return wall;
}

double nearestWall_mm(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3f>& wall) {
  double nearest = INFINITY;
  for (const Eigen::Vector3f& w : wall) nearest = std::min(nearest, (w.cast<double>() - p).norm());
  return nearest;
}

}  // namespace

TEST(LoopFormingInsertion, TheDrawnColonMovesWithTheLoopAndTheShaftStaysInItsMiddle) {
  LoopInsertion l;
  const std::vector<Eigen::Vector3f> wall = tubeAround(l.insertion.path.curve);
  const MovingLumen lumen(*l.motion, wall);
  EXPECT_NEAR(static_cast<double>(lumen.movingPoints()), 16.0 * (200.0 - 40.0) / 2.0, 3.0 * 16.0);  // the rings along the stretch
  EXPECT_EQ(lumen.pointsAt(l.loop.start_s), wall);
  for (double t : {l.loop.peak_s, l.loop.relaxed_s}) {
    const std::vector<Eigen::Vector3f> moved = lumen.pointsAt(t);
    const double depth = l.motion->shaftDepth_mm(t);
    double worst_moved = 0.0, worst_rest = 0.0;
    for (double arc = 600.0 - depth + 2.0; arc <= 600.0; arc += 5.0) {
      const Eigen::Vector3d shaft = l.motion->segmentFrames(t, {arc}).front().position_mm;
      worst_moved = std::max(worst_moved, std::abs(nearestWall_mm(shaft, moved) - kWallRadius_mm));
      worst_rest = std::max(worst_rest, std::abs(nearestWall_mm(shaft, wall) - kWallRadius_mm));
    }
    EXPECT_LT(worst_moved, 0.5) << "t = " << t;  // in the lumen's middle all along
    EXPECT_GT(worst_rest, 3.0) << "t = " << t;  // the colon as imaged: off its middle, or left
  }
}

TEST(LoopFormingInsertion, RefusesALoopItCannotForm) {
  LoopInsertion l;
  auto with = [&](LoopFormation loop) { return makeLoopFormingInsertionScenario(l.insertion, l.instrument, 20.0, loop); };
  LoopFormation beyond = l.loop, flat = l.loop, backwards = l.loop, short_stretch = l.loop, half = l.loop;
  beyond.to_mm = 5000.0;
  flat.bulge_mm = 0.0;
  backwards.peak_s = 9.0;
  short_stretch.to_mm = short_stretch.from_mm + 10.0;
  half.relaxed_fraction = 1.5;
  for (const LoopFormation& bad : {beyond, flat, backwards, short_stretch, half})
    EXPECT_THROW(with(bad), std::invalid_argument);
}

TEST(LoopFormingInsertion, ItsTruthForLoopEventsIsItsStartAndTipLag) {
  LoopInsertion l;
  const LoopTruth truth = loopTruthOf(*l.motion);
  EXPECT_DOUBLE_EQ(truth.start_s, 10.0);
  for (double t : {5.0, 12.0, 16.0}) EXPECT_DOUBLE_EQ(truth.tip_lag_mm(t), l.motion->tipLag_mm(t)) << t;
  EXPECT_GT(truth.tip_lag_mm(14.0), 10.0);
}
