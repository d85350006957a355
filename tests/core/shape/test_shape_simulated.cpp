// The shape on the simulated insertion along the demo colon (the benchmark's scenario, shorter),
// against the true centreline: each method's error, and a magnet near part of the shaft.
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

#include "core/common/units.h"
#include "core/shape/shape_error.h"
#include "tests/shape_scenario.h"

namespace flexnav {
namespace {

// The shape every 0.5 s as a live view gets it, and as a replay gets it (the 10 s look-ahead).
std::pair<ShapeError, ShapeError> liveAndReplayErrors(const testing::ShapeScenario& s) {
  ShapePipelineSettings live, replay;
  live.every_s = replay.every_s = 0.5;
  replay.look_ahead_s = 10.0;
  return {compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, live), s.truth.centrelines),
          compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, replay), s.truth.centrelines)};
}

const testing::ShapeScenario& scenario() {
  static const testing::ShapeScenario s = testing::makeShapeScenario(32, 30.0, 11);
  return s;
}

ShapeError errorOf(ShapeMethod method, const std::map<int, std::vector<ImuSample>>& samples, bool memory = true,
                   double look_ahead_s = 0.0) {
  ShapePipelineSettings settings;
  settings.method = method;
  settings.path_memory = memory;
  settings.look_ahead_s = look_ahead_s;
  settings.every_s = 0.5;
  return compareWithTruth(reconstructShapes(scenario().instrument, samples, scenario().tracked_base, settings),
                          scenario().truth.centrelines);
}

TEST(ShapeOnTheSimulator, SmoothBeatsLinksArcsAndThePaper) {
  const auto& s = scenario();
  const ShapeError smooth = errorOf(ShapeMethod::kSmooth, s.calibrated);
  const ShapeError arcs = errorOf(ShapeMethod::kArcs, s.calibrated);
  const ShapeError links = errorOf(ShapeMethod::kLinks, s.calibrated);
  const ShapeError paper = errorOf(ShapeMethod::kPaper, s.calibrated);
  const ShapeError instant = errorOf(ShapeMethod::kSmooth, s.calibrated, false);
  EXPECT_EQ(smooth.frames, 55);  // 3 s to 30 s every 0.5 s
  EXPECT_LT(smooth.rms_mm, 4.0);  // 2.97 measured; 10.9 without the path memory
  EXPECT_LT(smooth.tip_rms_mm, 9.0);
  EXPECT_LT(instant.rms_mm, 12.0);
  EXPECT_LT(smooth.rms_mm, arcs.rms_mm / 2.0);
  EXPECT_LT(smooth.rms_mm, links.rms_mm / 2.0);
  EXPECT_GT(paper.rms_mm, 1000.0);  // double integration drifts by metres
}

TEST(ShapeOnTheSimulator, TheLookAheadKnowsTheTipsLumenFromTheSensorsThatPassItLater) {
  // The benchmark's 120 s insertion: in the 30 s one above (1.3 m in 27 s) the tip's last 25 mm
  // are extrapolated as well as the next 10 s know them since the gyroscopes are aligned to their
  // accelerometers (tip 3.2 mm rms live, 3.4 replayed; 7.8 and 6.7 before).
  const auto [live, replay] = liveAndReplayErrors(testing::makeShapeScenario(32, 120.0, 11));
  EXPECT_EQ(replay.frames, live.frames);
  EXPECT_LT(replay.tip_rms_mm, 2.5);                    // 1.87 measured, 3.63 live
  EXPECT_LT(replay.tip_rms_mm, live.tip_rms_mm - 1.0);
  EXPECT_LT(replay.max_mm, live.max_mm / 1.5);          // 5.3 and 10.2
  EXPECT_LT(replay.rms_mm, live.rms_mm + 0.05);         // 0.98 and 1.01: no worse along the rest
}

// The replay smoother's inclination (orientation_smoother.h) against the forward run's, on the
// benchmark's four seeds of the 120 s insertion (flexnav_bench_shape's no-magnet rows).
TEST(ShapeOnTheSimulator, AReplaysInclinationWithoutTheLowPassLagBringsTheShapeCloser) {
  double forward_tip = 0.0, smoothed_tip = 0.0, forward_rms = 0.0, smoothed_rms = 0.0;
  for (const unsigned seed : {3u, 7u, 11u, 19u}) {
    const testing::ShapeScenario s = testing::makeShapeScenario(32, 120.0, seed);
    ShapePipelineSettings replay;
    replay.every_s = 0.5;
    replay.look_ahead_s = 10.0;
    const ShapeError smoothed = compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, replay), s.truth.centrelines);
    replay.smooth_inclination = false;
    const ShapeError forward = compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, replay), s.truth.centrelines);
    std::printf("seed %u: forward rms %.3f tip %.3f; smoothed rms %.3f tip %.3f\n", seed, forward.rms_mm, forward.tip_rms_mm,
                smoothed.rms_mm, smoothed.tip_rms_mm);
    EXPECT_LT(smoothed.tip_rms_mm, forward.tip_rms_mm + 0.15) << seed;  // seed 3: 2.23 -> 2.32, the others better
    forward_tip += forward.tip_rms_mm / 4.0;
    smoothed_tip += smoothed.tip_rms_mm / 4.0;
    forward_rms += forward.rms_mm / 4.0;
    smoothed_rms += smoothed.rms_mm / 4.0;
  }
  std::printf("mean: forward rms %.3f tip %.3f; smoothed rms %.3f tip %.3f\n", forward_rms, forward_tip, smoothed_rms, smoothed_tip);
  EXPECT_LT(smoothed_tip, forward_tip - 0.1);  // 2.47 -> 2.29 mm measured
  EXPECT_LT(smoothed_rms, forward_rms);        // 1.30 -> 1.19
}

TEST(ShapeOnTheSimulator, AMagnetNearSomeSensorsIsOutvotedByTheirNeighbours) {
  // Sensors 10-12 see the field turned 40 deg about up from 10 s to 20 s.
  auto disturbed = scenario().calibrated;
  const Eigen::AngleAxisd turn(40.0 * kDegToRad, Eigen::Vector3d::UnitZ());
  for (int id : {10, 11, 12})
    for (ImuSample& sample : disturbed[id])
      if (sample.t_s >= 10.0 && sample.t_s < 20.0) {
        // The field in the world turned, seen in the sensor frame: R^T turn R m, with R from the truth.
        const size_t n = static_cast<size_t>(std::lround(sample.t_s * 100.0));
        const Eigen::Quaterniond r = scenario().truth.poses[n * 32 + id].sensor_to_world.orientation;
        sample.mag_uT = r.conjugate() * (turn * (r * sample.mag_uT));
      }
  const ShapeError clean = errorOf(ShapeMethod::kSmooth, scenario().calibrated);
  const ShapeError with_magnet = errorOf(ShapeMethod::kSmooth, disturbed);
  EXPECT_LT(with_magnet.rms_mm, clean.rms_mm + 1.0);
  ShapePipelineSettings trusting;
  trusting.every_s = 0.5;
  trusting.orientation.field_disagreement_deg = 180.0;  // never reject: the magnet pulls the shape
  const ShapeError pulled = compareWithTruth(
      reconstructShapes(scenario().instrument, disturbed, scenario().tracked_base, trusting), scenario().truth.centrelines);
  EXPECT_GT(pulled.rms_mm, with_magnet.rms_mm + 2.0);
}

TEST(ShapeOnTheSimulator, AHandleTwistedSlowlyAndFastLeavesTheShapeAsItWas) {
  // The handle twisted as endoscopists do (drifts of 0.5-5 deg/s, turns up to 30 deg/s): once taken
  // for rest and learnt as gyro bias, it took a twisted insertion's shape from 1.5 to 54 mm rms.
  const testing::ShapeScenario s = testing::makeShapeScenario(32, 40.0, 11, true, {}, true);
  const auto [now, later] = liveAndReplayErrors(s);
  EXPECT_EQ(now.frames, 75);
  EXPECT_LT(now.rms_mm, 3.0);
  EXPECT_LT(now.tip_rms_mm, 7.0);
  EXPECT_LT(later.tip_rms_mm, now.tip_rms_mm);
}

TEST(ShapeOnTheSimulator, ATrackerFrameWithItsOwnUpGivesTheSameShapeInIt) {
  // An optical tracker's frame is never the AHRS's east-north-up: here it is turned 35 deg about
  // up and tilted 25 deg, 1 m away. With only a heading taken out at the cradle, the twisted
  // insertion's shape was 64 mm rms off in it; the cradle now finds the tracker's up.
  const testing::ShapeScenario s = testing::makeShapeScenario(32, 40.0, 11, true, {}, true);
  const Eigen::Isometry3d to_tracker = Eigen::Translation3d(120.0, -300.0, 900.0) *
                                       Eigen::AngleAxisd(35.0 * kDegToRad, Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(-25.0 * kDegToRad, Eigen::Vector3d::UnitX());
  std::vector<std::pair<double, Pose>> base;
  for (const auto& [t, pose] : s.truth.base_poses)
    base.emplace_back(t, Pose{to_tracker * pose.position_mm, Eigen::Quaterniond(to_tracker.linear()) * pose.orientation});
  std::vector<TruthCentreline> truth = s.truth.centrelines;
  for (TruthCentreline& c : truth)
    for (CentrelinePoint& p : c.points) p.position_mm = to_tracker * p.position_mm;
  ShapePipelineSettings live;
  live.every_s = 0.5;
  const ShapeError in_world = compareWithTruth(
      reconstructShapes(s.instrument, s.calibrated, PoseTrack(s.truth.base_poses), live), s.truth.centrelines);
  const ShapeError in_tracker =
      compareWithTruth(reconstructShapes(s.instrument, s.calibrated, PoseTrack(base), live), truth);
  EXPECT_EQ(in_tracker.frames, 75);
  EXPECT_LT(in_tracker.rms_mm, 3.0);
  // The same poses in another frame: 0.05 mm rms apart measured (rounding, as the frame is far off).
  EXPECT_NEAR(in_tracker.rms_mm, in_world.rms_mm, 0.15);
  EXPECT_NEAR(in_tracker.tip_rms_mm, in_world.tip_rms_mm, 0.3);
  std::printf("tracker frame: rms %.2f tip %.2f mm; world: rms %.2f tip %.2f mm\n", in_tracker.rms_mm, in_tracker.tip_rms_mm,
              in_world.rms_mm, in_world.tip_rms_mm);
}

TEST(ShapeOnTheSimulator, ThePathMemoryForgetsWhereThePathBendsFurther) {
  // Between 15 s and 25 s the path from 150 to 550 mm bends up to 30 % more: where the shaft
  // has been is no longer where the path is.
  const testing::ShapeScenario s = testing::makeShapeScenario(32, 35.0, 11, true, {150.0, 550.0, 0.3, 15.0, 25.0});
  ShapePipelineSettings with, without;
  with.every_s = without.every_s = 0.5;
  without.path_memory = false;
  const ShapeError remembered = compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, with),
                                                 s.truth.centrelines);
  const ShapeError instant = compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, without),
                                              s.truth.centrelines);
  EXPECT_LT(remembered.rms_mm, 5.0);
  EXPECT_LT(remembered.rms_mm, instant.rms_mm / 2.0);
}

TEST(ShapeOnTheSimulator, ALoopFormingIsReportedWithTheTipsLag) {
  // Between 20 and 29 s the path from 200 to 420 mm bulges 34 mm sideways (44 mm longer) and
  // relaxes to half by 45 s: the shaft's tip, beyond it, lags the handle. The sensors' slips
  // show the lag; the shape itself still takes the lumen for still (issue: the shape while a loop
  // forms), so its bounds hold what it does now: a change for the better shows, one for the
  // worse fails.
  const LoopFormation loop{200.0, 420.0, 34.0, 20.0, 29.0, 45.0, 0.5};
  const testing::ShapeScenario s = testing::makeLoopScenario(32, 60.0, 11, loop);
  EXPECT_NEAR(s.loop->extraLength_mm(29.0), 44.2, 0.5);
  EXPECT_GT(s.loop->tipLag_mm(29.0), 40.0);
  ShapePipelineSettings live;
  live.every_s = 0.5;
  const std::vector<TimedShape> shapes = reconstructShapes(s.instrument, s.calibrated, s.tracked_base, live);
  const testing::LoopEventCheck events = testing::checkLoopEvents(shapes, s.instrument, s.loop.get());
  std::printf("loop: reported at %.1f s, began %.1f s, tip lag error rms %.1f max %.1f mm\n", events.reported_s, events.began_s,
              events.lag_rms_mm, events.lag_max_mm);
  EXPECT_EQ(events.events, 1);
  EXPECT_NEAR(events.began_s, 20.0, 1.5);
  EXPECT_LT(events.reported_s, 26.0);
  EXPECT_LT(events.lag_max_mm, 5.0);
  const auto [now, later] = liveAndReplayErrors(s);
  EXPECT_EQ(now.frames, 115);
  EXPECT_LT(now.rms_mm, 3.5);
  EXPECT_LT(now.max_mm, 35.0);
  EXPECT_LT(later.tip_rms_mm, 8.5);
  std::printf("loop: live rms %.2f tip %.2f max %.1f; replay rms %.2f tip %.2f max %.1f\n", now.rms_mm, now.tip_rms_mm,
              now.max_mm, later.rms_mm, later.tip_rms_mm, later.max_mm);
}

// The same loop with a sensor at the tip (resources/instruments/tip_sensor_colonoscope.json): the
// tip's orientation is measured, so the live tip follows the loop better than the demo layout's,
// whose last 25 mm are extrapolated; the event is the same. What it does now (the issue on the
// shape while a loop forms has the targets): bounds that show a change either way.
TEST(ShapeOnTheSimulator, ASensorAtTheTipFollowsAFormingLoopCloserLive) {
  const LoopFormation loop{200.0, 420.0, 34.0, 20.0, 29.0, 45.0, 0.5};
  ShapeError live[2];
  for (const bool tip_sensor : {false, true}) {
    const testing::ShapeScenario s = testing::makeLoopScenario(32, 60.0, 11, loop, false, tip_sensor);
    EXPECT_DOUBLE_EQ(s.instrument.sensorArcs_mm().back(), tip_sensor ? 1600.0 : 1575.0);
    ShapePipelineSettings settings;
    settings.every_s = 0.5;
    const std::vector<TimedShape> shapes = reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings);
    EXPECT_EQ(testing::checkLoopEvents(shapes, s.instrument, s.loop.get()).events, 1);
    live[tip_sensor] = compareWithTruth(shapes, s.truth.centrelines);
    std::printf("%s: live rms %.2f tip %.2f max %.1f\n", tip_sensor ? "tip sensor" : "demo layout", live[tip_sensor].rms_mm,
                live[tip_sensor].tip_rms_mm, live[tip_sensor].max_mm);
  }
  EXPECT_LT(live[1].tip_rms_mm, live[0].tip_rms_mm - 0.5);
  EXPECT_LT(live[1].rms_mm, 3.5);
}

TEST(ShapeOnTheSimulator, NoLoopIsReportedWhereNoneForms) {
  const testing::ShapeScenario& s = scenario();
  ShapePipelineSettings live;
  live.every_s = 0.5;
  const std::vector<TimedShape> shapes = reconstructShapes(s.instrument, s.calibrated, s.tracked_base, live);
  EXPECT_EQ(testing::checkLoopEvents(shapes, s.instrument, nullptr).events, 0);
}

TEST(ShapeOnTheSimulator, ThePathMemoryStaysOutOfTheWayWhenTheShaftBendsInPlace) {
  // The cradle scenario: no insertion, the shaft bends where it lies, so nothing it has been
  // through tells where it is now. Error-free sensors: its 2 s bends exceed a real gyro's range.
  const InstrumentConfig instrument = testing::shapeInstrument(32);
  SimulationSettings settings;
  settings.mems = MemsSpec::ideal();
  const SimulationResult truth = simulateChain(*makeCradleScenario(instrument, 30.0, 30.0, 3), instrument, settings);
  ShapePipelineSettings with, without;
  with.every_s = without.every_s = 0.5;
  without.path_memory = false;
  const auto samples = bySensor(truth.imu);
  const PoseTrack base(truth.base_poses);
  const ShapeError remembered = compareWithTruth(reconstructShapes(instrument, samples, base, with), truth.centrelines);
  const ShapeError instant = compareWithTruth(reconstructShapes(instrument, samples, base, without), truth.centrelines);
  EXPECT_EQ(remembered.frames, 55);
  EXPECT_LT(remembered.rms_mm, instant.rms_mm * 1.02);
  EXPECT_LT(instant.rms_mm, 12.0);
}

TEST(ShapeOnTheSimulator, AMagnetBesideThePathIsOutvotedByTheWholeChain) {
  // 0.15 A m^2, 100 mm beside the path 300 mm in (core/sim/earth_model.h): the sensors that pass
  // it, and those that stay near it as the colon folds back, see up to 58 uT against the Earth's
  // 52. Each sensor's own tests (10 % and 10 deg) let most of it through, and a field changed for
  // 20 s became its new normal: the live tip was 26.5 mm rms against 4.1 without the magnet
  // (before the bias was learnt in motion).
  const double seconds = 120.0;
  const MagneticDipole magnet = testing::magnetBesidePath(testing::shapeInstrument(32), seconds, 300.0, 100.0, 0.15);
  const testing::ShapeScenario clean = testing::makeMagnetScenario(32, seconds, 3, {});
  const testing::ShapeScenario near = testing::makeMagnetScenario(32, seconds, 3, {magnet});
  ShapePipelineSettings live;
  live.every_s = 0.5;
  const auto tipOf = [&](const testing::ShapeScenario& s, const ShapePipelineSettings& settings) {
    return compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings), s.truth.centrelines);
  };
  const ShapeError without = tipOf(clean, live), with = tipOf(near, live);
  EXPECT_LT(with.tip_rms_mm, 1.25 * without.tip_rms_mm);  // 4.10 against 3.79 measured
  EXPECT_LT(with.rms_mm, without.rms_mm + 0.5);           // 1.44 and 1.06
  ShapePipelineSettings each_alone = live;                 // only each sensor's own tests
  each_alone.orientation.field_disagreement_deg = 180.0;
  each_alone.orientation.field_norm_tolerance_uT = 1e9;
  each_alone.orientation.field_dip_tolerance_deg = 180.0;
  EXPECT_GT(tipOf(near, each_alone).tip_rms_mm, 3.0 * without.tip_rms_mm);
}

}  // namespace
}  // namespace flexnav
