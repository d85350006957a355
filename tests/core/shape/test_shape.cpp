// The shape: exact cases (circles, straight lines), the cradle reference, the uncertainty model,
// loop detection on drawn loops, and refusals.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/calibration/sensor_calibration.h"
#include "core/common/units.h"
#include "core/shape/cradle_reference.h"
#include "core/shape/forming_loop.h"
#include "core/shape/lumen_atlas.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/loop_detection.h"
#include "core/shape/path_memory.h"
#include "core/shape/path_slip.h"
#include "core/shape/shape_pipeline.h"
#include "core/shape/shape_loops.h"
#include "core/shape/shape_reconstructor.h"
#include "core/shape/shape_series.h"
#include "tests/error_text.h"

namespace flexnav {
namespace {

// A circle of radius r in the xy plane starting at the origin heading +x, turning left.
Eigen::Vector3d circlePoint(double r, double s) { return {r * std::sin(s / r), r * (1.0 - std::cos(s / r)), 0.0}; }
Eigen::Vector3d circleTangent(double r, double s) { return {std::cos(s / r), std::sin(s / r), 0.0}; }

InstrumentConfig chain(int sensors, double spacing_mm) {
  InstrumentConfig c = makeUniformChain("test", sensors * spacing_mm + 25.0, 10.0, sensors, spacing_mm, 25.0);
  return c;
}

// Orientations of sensors (identity mounting) whose tangent follows a circle of radius r.
std::vector<Eigen::Quaterniond> onCircle(const InstrumentConfig& c, double r) {
  std::vector<Eigen::Quaterniond> q;
  for (const SensorMount& s : c.sensors) q.emplace_back(Eigen::AngleAxisd(s.arc_mm / r, Eigen::Vector3d::UnitZ()));
  return q;
}

double maxErrorOnCircle(const InstrumentShape& shape, double r, double up_to_arc) {
  double worst = 0.0;
  for (const CentrelineSample& p : shape.centreline)
    if (p.arc_mm <= up_to_arc) worst = std::max(worst, (p.position_mm - circlePoint(r, p.arc_mm)).norm());
  return worst;
}

TEST(ShapeCurve, ArcsBetweenTangentsOfACircleLieOnTheCircle) {
  std::vector<TangentKnot> knots;
  for (double s = 0.0; s <= 300.0; s += 50.0) knots.push_back({s, circleTangent(80.0, s)});
  const ShapeCurve curve({0, 0, 0}, knots, SegmentShape::kCircularArc);
  for (double s = 0.0; s <= 300.0; s += 7.0) {
    EXPECT_LT((curve.positionAt(s) - circlePoint(80.0, s)).norm(), 1e-9) << s;
    EXPECT_LT((curve.tangentAt(s) - circleTangent(80.0, s)).norm(), 1e-9) << s;
  }
}

TEST(ShapeCurve, StraightPastTheLastKnotAndSampledToTheEnd) {
  const ShapeCurve curve({1, 2, 3}, {{0.0, {0, 0, 1}}, {10.0, {0, 0, 1}}}, SegmentShape::kStraight);
  const auto samples = curve.sample(95.0, 10.0, {1, 0, 0});
  ASSERT_EQ(samples.size(), 11u);
  EXPECT_DOUBLE_EQ(samples.back().arc_mm, 95.0);
  EXPECT_LT((samples.back().position_mm - Eigen::Vector3d(1, 2, 98)).norm(), 1e-12);
  EXPECT_LT((samples.back().frame.col(1) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);  // normal kept
}

TEST(ShapeReconstructor, EveryMethodIsExactOnAStraightInstrument) {
  const InstrumentConfig c = chain(8, 50.0);
  const Pose base{{10, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()))};
  const std::vector<Eigen::Quaterniond> q(8, base.orientation);
  for (ShapeMethod m : {ShapeMethod::kLinks, ShapeMethod::kArcs, ShapeMethod::kSmooth}) {
    const InstrumentShape shape = ShapeReconstructor(c, m).reconstruct(base, q);
    const Eigen::Vector3d tip = base.transformPoint({c.length_mm, 0, 0});
    EXPECT_LT((shape.centreline.back().position_mm - tip).norm(), 1e-9) << shapeMethodName(m);
    EXPECT_EQ(shape.sensor_positions_mm.size(), 8u);
  }
}

TEST(ShapeReconstructor, ArcsAreExactOnACircleAndSmoothIsClose) {
  const InstrumentConfig c = chain(10, 50.0);  // sensors at 25..475 mm
  const double r = 150.0;                      // 19 deg between sensors
  const std::vector<Eigen::Quaterniond> q = onCircle(c, r);
  const Pose base;  // at the origin heading +x: the circle's start
  EXPECT_LT(maxErrorOnCircle(ShapeReconstructor(c, ShapeMethod::kArcs).reconstruct(base, q), r, 475.0), 1e-6);
  EXPECT_LT(maxErrorOnCircle(ShapeReconstructor(c, ShapeMethod::kSmooth).reconstruct(base, q), r, 475.0), 0.5);
  // Straight links cut the corners: millimetres off over half a metre.
  EXPECT_GT(maxErrorOnCircle(ShapeReconstructor(c, ShapeMethod::kLinks).reconstruct(base, q), r, 475.0), 1.0);
}

TEST(ShapeReconstructor, MountingRotationsAreTakenOut) {
  InstrumentConfig c = chain(10, 50.0);
  std::vector<Eigen::Quaterniond> q = onCircle(c, 150.0);
  for (size_t i = 0; i < c.sensors.size(); ++i) {
    c.sensors[i].sensor_to_segment = Eigen::AngleAxisd(0.2 + 0.1 * i, Eigen::Vector3d(1, 0.3, -0.2).normalized());
    q[i] = q[i] * c.sensors[i].sensor_to_segment;  // sensor to world = segment to world * sensor to segment
  }
  EXPECT_LT(maxErrorOnCircle(ShapeReconstructor(c, ShapeMethod::kArcs).reconstruct(Pose(), q), 150.0, 475.0), 1e-6);
}

TEST(ShapeUncertainty, GrowsFromTheBaseLikeARandomWalk) {
  const std::vector<double> sigma = shapeUncertainty_mm({50, 150}, {0, 100, 200, 300}, 0.01, 0.2);
  EXPECT_DOUBLE_EQ(sigma[0], 0.2);
  EXPECT_NEAR(sigma[1], std::hypot(0.2, 1.0), 1e-12);            // sensor 0 steers 0..100
  EXPECT_NEAR(sigma[3], std::sqrt(0.04 + 1.0 + 4.0), 1e-12);     // sensor 1 steers 100..300
  EXPECT_LT(sigma[2], sigma[3]);
}

TEST(CradleReference, RemovesHeadingOnTheWorldSideAndTheRestOnTheSensorSide) {
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, 0.4).normalized()));
  const Eigen::Quaterniond measured = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * expected *
                                      Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()));
  const OrientationCorrection c = cradleCorrection(measured, expected);
  EXPECT_LT(c.apply(measured).angularDistance(expected), 1e-12);
  EXPECT_NEAR(c.world_side.x(), 0.0, 1e-15);
  EXPECT_NEAR(c.world_side.y(), 0.0, 1e-15);
  EXPECT_NEAR(c.headingOffset_rad(), -0.3, 0.03);  // the tilt leaks a little into heading
}

namespace {

// 32 sensors in a straight cradle along the base frame's x, each AHRS off by its own small
// rotation on the sensor side (an accelerometer's axes, 0.5 deg or so), the base frame tilted
// against the AHRS's east-north-up by `frame_tilt`.
Eigen::Vector3d cradleUpOf(const Eigen::Quaterniond& frame_tilt) {
  std::vector<Eigen::Quaterniond> measured, expected;
  for (int i = 0; i < 32; ++i) {
    const Eigen::Quaterniond truth(Eigen::AngleAxisd(0.4 * i, Eigen::Vector3d::UnitX()));  // each sensor mounted at its own roll
    const Eigen::Vector3d axis(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1.0));
    const Eigen::Quaterniond own(Eigen::AngleAxisd(0.5 * kDegToRad, axis.normalized()));
    expected.push_back(truth);
    measured.push_back(frame_tilt.conjugate() * truth * own);
  }
  return cradleUp(measured, expected);
}

}  // namespace

TEST(CradleReference, AFrameLevelWithinWhatTheSensorsCanTellKeepsZUp) {
  // The sensors' own rotations average to a tilt of a tenth of a degree or so: not the frame's.
  EXPECT_EQ(cradleUpOf(Eigen::Quaterniond::Identity()), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(cradleUpOf(Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * kDegToRad, Eigen::Vector3d::UnitY()))), Eigen::Vector3d::UnitZ());
  // A tracker's frame tilted 1 deg or 25 deg is found to a few hundredths of a degree.
  for (double tilt_deg : {1.0, 25.0}) {
    const Eigen::Quaterniond tilt(Eigen::AngleAxisd(tilt_deg * kDegToRad, Eigen::Vector3d(1, 2, 0).normalized()));
    const Eigen::Vector3d up = cradleUpOf(tilt);
    EXPECT_LT(std::acos(std::min(1.0, up.dot(tilt * Eigen::Vector3d::UnitZ()))) * kRadToDeg, 0.15) << tilt_deg;
  }
}

TEST(PathMemory, HoldsWhatTheSensorsSawWhereTheShaftIsNow) {
  PathMemory memory;
  const Eigen::Vector3d east(1, 0, 0), north(0, 1, 0);
  // One sensor at arc 100 pushed in from depth 0 to 50 mm: it saw east all the way.
  for (int n = 0; n <= 50; ++n) memory.observe(0.1 * n, n, {100.0}, {east});
  const std::vector<WeightedTangent> held = memory.along(5.0, 50.0, 200.0, {});
  ASSERT_EQ(held.size(), 11u);  // path arcs 100..150 every 5 mm, now at shaft arcs 50..100
  EXPECT_DOUBLE_EQ(held.front().arc_mm, 50.0);
  EXPECT_DOUBLE_EQ(held.back().arc_mm, 100.0);
  for (const auto& h : held) EXPECT_LT((h.tangent - east).norm(), 1e-12);
  // Now it sees north at path arc 150: the path changed there, 25 mm around it is forgotten.
  memory.observe(5.1, 50.0, {100.0}, {north});
  const std::vector<WeightedTangent> after = memory.along(5.1, 50.0, 200.0, {});
  ASSERT_EQ(after.size(), 6u);  // path arcs 100..120 kept, 150 anew
  EXPECT_LT((after.back().tangent - north).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(after[4].arc_mm, 70.0);
  // Where a sensor is now, the memory keeps out of its way.
  EXPECT_EQ(memory.along(5.1, 50.0, 200.0, {102.0}).size(), 5u);  // 50..70; 100 is the sensor's
}

TEST(PathMemory, AnImplausibleDepthIsRefusedNotOverflowed) {
  // A base 1e22 mm away once overflowed the cell index and aborted in map::erase.
  PathMemory memory;
  const std::string error = testing::errorOf([&] { memory.observe(0.0, 1e22, {100.0}, {Eigen::Vector3d::UnitX()}); });
  EXPECT_NE(error.find("insertion depth is beyond 1000 km"), std::string::npos) << error;
  EXPECT_THROW(memory.along(0.0, std::nan(""), 1600.0, {}), std::invalid_argument);
  EXPECT_NO_THROW(memory.observe(0.0, 5e8, {100.0}, {Eigen::Vector3d::UnitX()}));  // 500 km: nonsense, but no overflow
}

TEST(PathMemory, TwoMemoriesCombineCellByCell) {
  const Eigen::Vector3d east(1, 0, 0), north(0, 1, 0);
  const std::vector<WeightedTangent> before{{10.0, east, 1.0}, {15.0, east, 0.25}, {25.0, east, 0.5}};
  const std::vector<WeightedTangent> after{{10.0, north, 1.0}, {15.0, north, 0.25}, {20.0, north, 0.5}, {25.0, north, 1.0}};
  const std::vector<WeightedTangent> both = combineHeld(before, after, 1.0);
  ASSERT_EQ(both.size(), 4u);
  EXPECT_LT((both[0].tangent - east).norm(), 1e-12);  // the first is full there: the second adds nothing
  EXPECT_DOUBLE_EQ(both[0].weight, 1.0);
  EXPECT_LT((both[1].tangent - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-12);  // equal weights: half-way
  EXPECT_DOUBLE_EQ(both[1].weight, 0.5);
  EXPECT_DOUBLE_EQ(both[2].arc_mm, 20.0);  // the second alone
  EXPECT_LT((both[3].tangent - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-12);  // topped up by 0.5
  EXPECT_DOUBLE_EQ(both[3].weight, 1.0);
}

std::vector<CentrelineSample> polylineSamples(const std::vector<Eigen::Vector3d>& points) {
  std::vector<CentrelineSample> line;
  double arc = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    if (k > 0) arc += (points[k] - points[k - 1]).norm();
    CentrelineSample s;
    s.arc_mm = arc;
    s.position_mm = points[k];
    line.push_back(s);
  }
  return line;
}

// A shaft drawn by its heading along the arc: straight, then turning `turn_deg` over `loop_mm`
// (with a little wobble out of the plane), then straight again.
std::vector<Eigen::Vector3d> drawnShaft(double turn_deg, double loop_mm) {
  std::vector<Eigen::Vector3d> p{{0, 0, 0}};
  for (double s = 5.0; s <= 300.0 + loop_mm + 300.0; s += 5.0) {
    const double into_loop = std::clamp(s - 300.0, 0.0, loop_mm) / loop_mm;
    const double heading = kPi / 2 + turn_deg * kDegToRad * into_loop;
    p.push_back(p.back() + 5.0 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.05 * std::sin(6.0 * into_loop)));
  }
  return p;
}

// A lumen bending in one plane at 1/60 mm: its tangent at path arc s.
Eigen::Vector3d bentLumenTangent(double s) { return {std::cos(s / 60.0), std::sin(s / 60.0), 0.0}; }

TEST(LumenAtlas, KeepsWhatTheFirstPassFoundAndInterpolates) {
  LumenAtlas atlas;
  const Eigen::Vector3d east(1, 0, 0), north(0, 1, 0);
  atlas.observe(0.0, {100.0, 105.0}, {east, north});
  atlas.observe(0.5, {100.0}, {east});   // within its first second: averaged in
  atlas.observe(5.0, {100.0}, {north});  // a later pass: not
  EXPECT_LT((atlas.at(100.0) - east).norm(), 1e-12);
  EXPECT_LT((atlas.at(102.5) - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-12);
  EXPECT_TRUE(atlas.at(107.0).isZero());  // the cell after 105 holds nothing
  EXPECT_TRUE(atlas.at(1e300).isZero());
}

TEST(PathSlip, FindsHowFarASensorSlippedBackAlongABentLumen) {
  LumenAtlas atlas;
  for (double s = 0.0; s <= 400.0; s += 1.0) atlas.observe(0.0, {s}, {bentLumenTangent(s)});
  // Sensors at shaft arcs 0, 50, 380 and 430 with the shaft 80 mm short of the entry: the first two
  // are outside; the others, placed at path arcs 300 and 350, sit 12 mm behind that.
  const std::vector<double> arcs{0.0, 50.0, 380.0, 430.0};
  const double depth = -80.0;
  const std::vector<Eigen::Vector3d> tangents{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(),
                                              bentLumenTangent(300.0 - 12.0), bentLumenTangent(350.0 - 12.0)};
  PathSlip slip;
  std::vector<double> slips;
  for (int n = 0; n < 400; ++n) slips = slip.update(atlas, depth, arcs, tangents);
  EXPECT_EQ(slips[0], 0.0);  // outside the patient
  EXPECT_NEAR(slips[2], 12.0, 0.5);
  EXPECT_NEAR(slips[3], 12.0, 0.5);
  // In a straight lumen nothing tells: the slip stays.
  LumenAtlas straight;
  for (double s = 0.0; s <= 400.0; s += 1.0) straight.observe(0.0, {s}, {Eigen::Vector3d::UnitX()});
  PathSlip still;
  for (int n = 0; n < 100; ++n) slips = still.update(straight, 100.0, arcs, std::vector<Eigen::Vector3d>(4, Eigen::Vector3d::UnitX()));
  for (double s : slips) EXPECT_EQ(s, 0.0);
}

TEST(FormingLoop, ReportsTheTipsLagWhereTheSlipsRiseAndEndsWhenReduced) {
  const std::vector<double> arcs{0, 100, 200, 300, 400, 500};
  FormingLoopDetector detector;
  std::optional<FormingLoop> seen;
  double reported = -1.0, ended = -1.0;
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.1 * k;
    // A loop between shaft arcs 200 and 300 grows 40 mm from 20 to 30 s and is reduced from 40 to 45 s;
    // the slips jitter by up to 1 mm.
    const double grown = 40.0 * std::clamp((t - 20.0) / 10.0, 0.0, 1.0) * (1.0 - std::clamp((t - 40.0) / 5.0, 0.0, 1.0));
    std::vector<double> slips;
    for (size_t i = 0; i < arcs.size(); ++i)
      slips.push_back((i >= 3 ? grown : i == 2 ? 0.5 * grown : 0.0) + std::sin(7.0 * t + i));
    const auto loop = detector.update(t, 10.0 * t, arcs, slips);
    if (loop && reported < 0.0) reported = t;
    if (!loop && reported > 0.0 && ended < 0.0) ended = t;
    if (loop && std::abs(t - 30.0) < 1e-9) seen = loop;
  }
  ASSERT_TRUE(seen);
  EXPECT_GT(reported, 21.0);   // 6 mm and held for 1 s: by 22.5 s
  EXPECT_LT(reported, 23.0);
  EXPECT_NEAR(seen->began_s, 20.0, 1.0);
  EXPECT_NEAR(seen->tip_lag_mm, 40.0, 2.5);
  EXPECT_NEAR(seen->inserted_mm, 100.0, 10.0);
  EXPECT_EQ(seen->arc_from_mm, 100.0);  // the last still below 10 % of the rise
  EXPECT_EQ(seen->arc_to_mm, 300.0);    // the first beyond 90 %
  EXPECT_GT(ended, 42.0);
  EXPECT_LT(ended, 45.0);
  // Jitter alone is no loop.
  FormingLoopDetector quiet;
  for (int k = 0; k <= 600; ++k) {
    std::vector<double> slips;
    for (size_t i = 0; i < arcs.size(); ++i) slips.push_back(2.0 * std::sin(3.0 * 0.1 * k + i));
    EXPECT_FALSE(quiet.update(0.1 * k, k, arcs, slips));
  }
}

TEST(LoopDetection, FindsADrawnAlphaLoopWithItsArcRange) {
  // 420 deg over 330 mm: the way out crosses the way in, as an alpha loop does.
  const std::vector<LoopEvent> loops = detectLoops(polylineSamples(drawnShaft(420.0, 330.0)));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].view, "z");
  EXPECT_GT(loops[0].arc_from_mm, 200.0);  // the loop is the stretch from arc 300 to 630
  EXPECT_LT(loops[0].arc_to_mm, 730.0);
  EXPECT_GT(std::abs(loops[0].turning_deg), 300.0);
}

TEST(LoopDetection, AHalfTurnIsNoLoop) {
  EXPECT_TRUE(detectLoops(polylineSamples(drawnShaft(180.0, 200.0))).empty());
}

TEST(LoopDetection, NoLoopInAnSBendOrAStraightLine) {
  std::vector<Eigen::Vector3d> s_bend;
  for (double y = 0.0; y < 600.0; y += 10.0) s_bend.emplace_back(80.0 * std::sin(y / 60.0), y, 0);
  EXPECT_TRUE(detectLoops(polylineSamples(s_bend)).empty());
  std::vector<Eigen::Vector3d> line;
  for (double z = 0.0; z < 600.0; z += 10.0) line.emplace_back(0.001 * z, 0, z);  // along a view axis too
  EXPECT_TRUE(detectLoops(polylineSamples(line)).empty());
}

std::map<int, std::vector<ImuSample>> restingChain(const InstrumentConfig& c, int samples) {
  std::map<int, std::vector<ImuSample>> chain;
  for (const SensorMount& s : c.sensors)
    for (int n = 0; n < samples; ++n) {
      ImuSample x;
      x.t_s = 0.01 * n;
      x.sensor = s.id;
      x.accel_mps2 = {0, 0, kStandardGravity_mps2};
      x.mag_uT = {0, 21.1, -45.3};
      chain[s.id].push_back(x);
    }
  return chain;
}

TEST(ShapePipeline, ARestingLevelChainHeadingNorthIsStraightNorth) {
  InstrumentConfig c = chain(4, 50.0);
  c.base.orientation = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ());  // x axis to north
  ShapePipelineSettings settings;
  const auto shapes = reconstructShapes(c, restingChain(c, 501), PoseTrack(), settings);
  ASSERT_EQ(shapes.size(), 21u);  // from the cradle's end at 3 s to 5 s, every 0.1 s
  EXPECT_NEAR(shapes.front().t_s, 3.0, 1e-9);
  EXPECT_LT((shapes.back().shape.centreline.back().position_mm - Eigen::Vector3d(0, c.length_mm, 0)).norm(), 1e-6);
}

TEST(ShapePipeline, TheLookAheadGivesTheSameShapesOnceItsSecondsHavePassed) {
  InstrumentConfig c = chain(4, 50.0);
  ShapePipelineSettings settings;
  settings.look_ahead_s = 1.0;
  const auto samples = restingChain(c, 501);
  const auto shapes = reconstructShapes(c, samples, PoseTrack(), settings);
  ShapePipelineSettings live;
  const auto live_shapes = reconstructShapes(c, samples, PoseTrack(), live);
  ASSERT_EQ(shapes.size(), live_shapes.size());  // the last second's too, when the recording ends
  for (size_t k = 0; k < shapes.size(); ++k) {
    EXPECT_DOUBLE_EQ(shapes[k].t_s, live_shapes[k].t_s);
    EXPECT_LT((shapes[k].shape.centreline.back().position_mm - live_shapes[k].shape.centreline.back().position_mm).norm(), 1e-6);
  }
  // Pushed one instant at a time, the first shape (3 s) comes with the sample 1 s later.
  LookAheadTracker tracker(c, settings);
  std::vector<ImuSample> row(4);
  for (int n = 0; n < 500; ++n) {
    for (int i = 0; i < 4; ++i) row[i] = samples.at(i)[n];
    const std::vector<TimedShape> ready = tracker.push(row, c.base, 0.01);
    if (n < 400) {
      ASSERT_TRUE(ready.empty()) << n;
    }
    if (n == 400) {
      ASSERT_EQ(ready.size(), 1u);
      EXPECT_NEAR(ready[0].t_s, 3.0, 1e-9);
    }
  }
  settings.method = ShapeMethod::kArcs;
  EXPECT_EQ(testing::errorOf([&] { LookAheadTracker(c, settings); }), "the look-ahead needs the smooth shape with the path memory");
}

TEST(ShapePipeline, RefusesWhatItCannotUse) {
  const InstrumentConfig c = chain(4, 50.0);
  ShapePipelineSettings settings;
  auto missing = restingChain(c, 500);
  missing.erase(2);
  EXPECT_EQ(testing::errorOf([&] { reconstructShapes(c, missing, PoseTrack(), settings); }), "sensor 2 has no samples");
  auto shifted = restingChain(c, 500);
  shifted[3][10].t_s += 0.005;
  EXPECT_EQ(testing::errorOf([&] { reconstructShapes(c, shifted, PoseTrack(), settings); }),
            "sensor 3's sample times differ from sensor 0's");
  auto nan = restingChain(c, 500);
  nan[1][7].gyro_radps.x() = std::nan("");
  EXPECT_EQ(testing::errorOf([&] { reconstructShapes(c, nan, PoseTrack(), settings); }),
            "sensor 1 has a non-finite sample at t = 0.070000 s");
  auto moving = restingChain(c, 500);
  for (auto& [id, list] : moving)
    for (auto& s : list) s.gyro_radps = {0.5 * std::sin(s.t_s * 7.0), 0, 0};
  // It moves from the start: the still start it needs is 1 s, and the error says how long it had.
  EXPECT_NE(testing::errorOf([&] { reconstructShapes(c, moving, PoseTrack(), settings); }).find("rested only 0.5"),
            std::string::npos);
  settings.method = ShapeMethod::kPaper;
  settings.cradle_s = 0.0;
  EXPECT_NE(testing::errorOf([&] { reconstructShapes(c, restingChain(c, 50), PoseTrack(), settings); }).find("still start"),
            std::string::npos);
}

// A chain that trembles in its cradle at 4 Hz, 2.6 deg/s: too little to be seen leaving it
// (CradleStart's 3 deg/s), too much for the AHRS to call it rest (2 deg/s off its low-pass).
// Uncalibrated sensors read a resting chain so: the refusal names the missing calibration then.
TEST(ShapePipeline, AChainNotAtRestInItsCradleIsRefusedSayingWhetherItsSamplesWereCalibrated) {
  const InstrumentConfig c = chain(4, 50.0);
  auto trembling = restingChain(c, 500);
  for (auto& [id, list] : trembling)
    for (auto& s : list) s.gyro_radps = {0.045 * std::sin(2.0 * kPi * 4.0 * s.t_s), 0, 0};
  ShapePipelineSettings settings;
  EXPECT_EQ(testing::errorOf([&] { reconstructShapes(c, trembling, PoseTrack(), settings); }),
            "the instrument did not rest in its cradle for the first 3 s: its sensors read motion there "
            "(a cradle time of 0 goes without it)");
  settings.samples_calibrated = false;
  EXPECT_EQ(testing::errorOf([&] { reconstructShapes(c, trembling, PoseTrack(), settings); }),
            "the instrument did not rest in its cradle for the first 3 s as its uncalibrated sensors read it: no chain "
            "calibration was given (or one that changes nothing); give the one from `flexnav calibrate --chain` (a cradle "
            "time of 0 goes without the cradle)");
  settings.cradle_s = 2.5;
  EXPECT_NE(testing::errorOf([&] { reconstructShapes(c, trembling, PoseTrack(), settings); }).find("the first 2.5 s "),
            std::string::npos);
}

TEST(SensorCalibration, OnlyOneThatChangesASampleCalibrates) {
  std::map<int, SensorCalibration> calibration;
  EXPECT_FALSE(changesSamples(calibration));
  calibration[0] = SensorCalibration();
  calibration[1] = SensorCalibration();
  EXPECT_FALSE(changesSamples(calibration));  // identities: the samples as they came
  calibration[1].gyro_bias_radps.z() = 0.01;
  EXPECT_TRUE(changesSamples(calibration));
  calibration[1] = SensorCalibration();
  calibration[1].mag.offset.x() = 20.0;
  EXPECT_TRUE(changesSamples(calibration));
}

}  // namespace

namespace {

// 60 s of shapes every 0.1 s: the slips of FormingLoop.ReportsTheTipsLag... (a loop 40 mm deep
// from 20 to 30 s, reduced from 40 to 45 s), pushed in at 10 mm/s; the shaft drawn with an alpha
// loop from 50 to 52 s, straight otherwise.
std::vector<TimedShape> loopingSeries(const std::vector<double>& arcs) {
  const std::vector<CentrelineSample> alpha = polylineSamples(drawnShaft(420.0, 330.0));
  const std::vector<CentrelineSample> straight = polylineSamples(drawnShaft(0.0, 330.0));
  std::vector<TimedShape> shapes;
  for (int k = 0; k <= 600; ++k) {
    TimedShape shape;
    shape.t_s = 0.1 * k;
    shape.depth_mm = 10.0 * shape.t_s;
    const double grown = 40.0 * std::clamp((shape.t_s - 20.0) / 10.0, 0.0, 1.0) * (1.0 - std::clamp((shape.t_s - 40.0) / 5.0, 0.0, 1.0));
    for (size_t i = 0; i < arcs.size(); ++i)
      shape.slips_mm.push_back((i >= 3 ? grown : i == 2 ? 0.5 * grown : 0.0) + std::sin(7.0 * shape.t_s + i));
    shape.shape.centreline = shape.t_s >= 50.0 && shape.t_s < 52.0 - 1e-9 ? alpha : straight;
    shapes.push_back(shape);
  }
  return shapes;
}

}  // namespace

TEST(ShapeLoops, EachShapesCoilsAndTheFormingLoopOfOneDetectorFedInTurn) {
  const std::vector<double> arcs{0, 100, 200, 300, 400, 500};
  const std::vector<TimedShape> shapes = loopingSeries(arcs);
  const std::vector<ShapeLoops> loops = loopsOfShapes(shapes, arcs);
  ASSERT_EQ(loops.size(), shapes.size());
  const std::vector<std::optional<FormingLoop>> forming_only = formingLoopsOf(shapes, arcs);
  FormingLoopDetector detector;
  std::size_t coiled = 0, forming = 0;
  double largest_lag = 0.0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const std::optional<FormingLoop> expected = detector.update(shapes[i].t_s, shapes[i].depth_mm, arcs, shapes[i].slips_mm);
    ASSERT_EQ(loops[i].forming.has_value(), expected.has_value()) << shapes[i].t_s;
    if (expected) EXPECT_EQ(loops[i].forming->tip_lag_mm, expected->tip_lag_mm);
    if (expected) ++forming, largest_lag = std::max(largest_lag, expected->tip_lag_mm);
    coiled += !loops[i].coils.empty();
    EXPECT_EQ(forming_only[i].has_value(), expected.has_value());
  }
  EXPECT_EQ(coiled, 20u);  // the 2 s of the alpha loop
  EXPECT_GT(forming, 150u);  // from about 22 s to about 43 s
  const std::vector<FormingLoopSummary> summaries = formingLoopSummaries(shapes, loops);
  ASSERT_EQ(summaries.size(), 1u);
  EXPECT_NEAR(summaries[0].began_s, 20.0, 1.0);
  EXPECT_GT(summaries[0].seen_s, 21.0);
  EXPECT_LT(summaries[0].seen_s, 23.0);
  EXPECT_EQ(summaries[0].tip_lag_mm, largest_lag);
  EXPECT_NEAR(summaries[0].tip_lag_mm, 40.0, 2.5);
  EXPECT_EQ(summaries[0].arc_from_mm, 100.0);
  EXPECT_EQ(summaries[0].arc_to_mm, 300.0);
}

TEST(ShapeLoops, OneSummaryPerLoopBeginningWithItsLargestLagAndWhere) {
  std::vector<TimedShape> shapes(5);
  for (size_t i = 0; i < shapes.size(); ++i) shapes[i].t_s = static_cast<double>(i);
  std::vector<ShapeLoops> loops(5);
  loops[1].forming = FormingLoop{0.5, 100.0, 200.0, 7.0, 50.0};
  loops[2].forming = FormingLoop{0.5, 120.0, 220.0, 9.0, 60.0};
  loops[4].forming = FormingLoop{3.5, 300.0, 400.0, 6.5, 20.0};
  const std::vector<FormingLoopSummary> s = formingLoopSummaries(shapes, loops);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].began_s, 0.5);
  EXPECT_EQ(s[0].seen_s, 1.0);
  EXPECT_EQ(s[0].tip_lag_mm, 9.0);
  EXPECT_EQ(s[0].arc_from_mm, 120.0);
  EXPECT_EQ(s[0].arc_to_mm, 220.0);
  EXPECT_EQ(s[1].began_s, 3.5);
  EXPECT_EQ(s[1].seen_s, 4.0);
  EXPECT_EQ(s[1].tip_lag_mm, 6.5);
  EXPECT_EQ(s[1].arc_from_mm, 300.0);
  EXPECT_NE(testing::errorOf<std::invalid_argument>([&] { formingLoopSummaries(shapes, {}); }), "");
}

TEST(ShapeSeries, TheShapesOfTheFirstSecondsCountedFromTheFirst) {
  std::vector<TimedShape> shapes(11);
  for (size_t i = 0; i < shapes.size(); ++i) shapes[i].t_s = 2.0 + 0.1 * static_cast<double>(i);
  EXPECT_EQ(shapesWithin(shapes, 0.5), 6u);  // 2.0 .. 2.5, the last within the times' rounding
  EXPECT_EQ(shapesWithin(shapes, 0.0), 11u);
  EXPECT_EQ(shapesWithin(shapes, 60.0), 11u);
  EXPECT_EQ(shapesWithin({}, 1.0), 0u);
}

}  // namespace flexnav
