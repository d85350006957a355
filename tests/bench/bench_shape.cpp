// The shape's accuracy and speed (issue: "the instrument's whole shape"). First a table: every
// method on the simulated insertion (120 s, ICM-20948-class sensors calibrated beforehand, base
// tracked with 0.2 mm noise) for 32 sensors 50 mm apart, 16 at 100 mm and 8 at 200 mm, against
// the true centreline at the same arc; then the time of one reconstruction.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include <benchmark/benchmark.h>

#include "core/shape/loop_detection.h"
#include "core/shape/lumen_atlas.h"
#include "core/shape/path_slip.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_paper.h"
#include "tests/shape_scenario.h"

namespace {

using namespace flexnav;

// The truth's own orientations through the same reconstruction: the method's floor.
ShapeError floorWithTrueOrientations(const testing::ShapeScenario& s, ShapeMethod method) {
  const ShapeReconstructor reconstructor(s.instrument, method);
  const size_t sensors = s.instrument.sensors.size();
  std::vector<TimedShape> shapes;
  for (const TruthCentreline& c : s.truth.centrelines) {
    const size_t n = static_cast<size_t>(std::lround(c.t_s * 100.0));
    std::vector<Eigen::Quaterniond> q;
    for (size_t i = 0; i < sensors; ++i) q.push_back(s.truth.poses[n * sensors + i].sensor_to_world.orientation);
    shapes.push_back({c.t_s, reconstructor.reconstruct(s.truth.base_poses[n].second, q), 0.0, {}, {}});
  }
  return compareWithTruth(shapes, s.truth.centrelines);
}

// Loop events of the reconstruction against those of the truth, time by time.
void printLoopAgreement(const std::vector<TimedShape>& shapes, const std::vector<TruthCentreline>& truth) {
  int times = 0, truth_loops = 0, agree = 0;
  for (const TimedShape& shape : shapes)
    for (const TruthCentreline& c : truth) {
      if (std::abs(c.t_s - shape.t_s) > 1e-6) continue;
      std::vector<CentrelineSample> line;
      for (size_t k = 0; k < c.points.size(); k += 10) {
        CentrelineSample p;
        p.arc_mm = c.points[k].arc_mm;
        p.position_mm = c.points[k].position_mm;
        line.push_back(p);
      }
      const std::vector<LoopEvent> expected = detectLoops(line), found = detectLoops(shape.shape.centreline);
      const bool overlap = !expected.empty() && !found.empty() && found[0].arc_from_mm < expected[0].arc_to_mm &&
                           expected[0].arc_from_mm < found[0].arc_to_mm;
      ++times;
      truth_loops += expected.empty() ? 0 : 1;
      agree += (expected.empty() && found.empty()) || overlap ? 1 : 0;
    }
  std::printf("loops (smooth, 32 sensors): the truth has one at %d of %d times; the reconstruction agrees "
              "(none, or overlapping arc ranges) at %d\n", truth_loops, times, agree);
}

void printRow(const InstrumentConfig& instrument, const char* method, const char* orientations, const ShapeError& e,
              double seconds) {
  const std::vector<double> arcs = instrument.sensorArcs_mm();
  const int sensors = static_cast<int>(arcs.size());
  std::printf("| %2d x %3.0f mm | %-10s | %-6s | %8.2f | %8.1f | %8.2f | %8.1f | %5d | %6.1f |\n", sensors,
              (arcs.back() - arcs.front()) / (sensors - 1),
              method, orientations, e.rms_mm, e.max_mm, e.tip_rms_mm, e.tip_max_mm, e.frames, seconds);
}

// `smooth` on the recording with hindsight: the path memory also holds the next 10 s.
void lookAheadRow(const testing::ShapeScenario& s) {
  ShapePipelineSettings settings;
  settings.every_s = 0.5;
  settings.look_ahead_s = 10.0;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<TimedShape> shapes = reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printRow(s.instrument, "smooth+10s", "AHRS", compareWithTruth(shapes, s.truth.centrelines), run_s);
}

// The path from 150 to 550 mm bends up to 30 % more (radius 30 -> 23 mm) from 40 % to 60 % of the procedure.
void deformingPathRows(double seconds) {
  const PathDeformation deformation{150.0, 550.0, 0.3, 0.4 * seconds, 0.6 * seconds};
  const testing::ShapeScenario s = testing::makeShapeScenario(32, seconds, 7, true, deformation);
  std::printf("the same, the path from 150 to 550 mm bending up to 30 %% more between %.0f and %.0f s:\n",
              deformation.start_s, deformation.end_s);
  lookAheadRow(s);
  for (bool memory : {true, false}) {
    ShapePipelineSettings settings;
    settings.every_s = 0.5;
    settings.path_memory = memory;
    const std::vector<TimedShape> shapes = reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings);
    printRow(s.instrument, memory ? "smooth" : "smooth now", "AHRS", compareWithTruth(shapes, s.truth.centrelines), 0.0);
  }
}

// The same insertion with other sensors, noise and base noise (seeds): `smooth` over several runs;
// `twist`: the handle twisted (each seed its own twist).
void seedSpreadRows(double seconds, const std::vector<int>& sensor_counts, bool twist,
                    double entry_pitch_deg = std::nan(""), bool tip_sensor = false) {
  const std::vector<std::uint64_t> seeds{3, 7, 11, 19};
  std::printf("smooth over seeds 3, 7, 11, 19 (each its own sensors, calibration and noise)%s%s%s: mean (worst)\n",
              twist ? ", the handle twisted" : "", std::isnan(entry_pitch_deg) ? "" : ", entering steeply",
              tip_sensor ? ", the last sensor at the tip" : "");
  std::printf("| sensors | replay rms | replay tip rms | live rms | live tip rms |\n|---|---|---|---|---|\n");
  for (int sensors : sensor_counts) {
    double sum[4] = {0, 0, 0, 0}, worst[4] = {0, 0, 0, 0};
    for (std::uint64_t seed : seeds) {
      const testing::ShapeScenario s = testing::makeShapeScenario(sensors, seconds, seed, true, {}, twist, entry_pitch_deg, tip_sensor);
      for (int replay = 0; replay < 2; ++replay) {
        ShapePipelineSettings settings;
        settings.every_s = 0.5;
        settings.look_ahead_s = replay ? 10.0 : 0.0;
        const ShapeError e = compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings),
                                              s.truth.centrelines);
        const int k = replay ? 0 : 2;
        for (auto [i, v] : {std::pair{k, e.rms_mm}, std::pair{k + 1, e.tip_rms_mm}}) {
          sum[i] += v / seeds.size();
          worst[i] = std::max(worst[i], v);
        }
      }
    }
    std::printf("| %2d | %.2f (%.2f) | %.2f (%.2f) | %.2f (%.2f) | %.2f (%.2f) |\n", sensors, sum[0], worst[0], sum[1],
                worst[1], sum[2], worst[2], sum[3], worst[3]);
    std::fflush(stdout);
  }
}

// The strongest field any sensor read, uT: how far the magnet took it from the Earth's 50.
double strongestField_uT(const testing::ShapeScenario& s) {
  double strongest = 0.0;
  for (const auto& [sensor, samples] : s.calibrated)
    for (const ImuSample& sample : samples) strongest = std::max(strongest, sample.mag_uT.norm());
  return strongest;
}

// A magnet (0.15 A m^2) 100 mm beside the path, level with 300 mm into it, so that most sensors
// pass it; the same seeds and motion without it. Target: tip rms with it <= 1.15x without.
void magnetRows(double seconds) {
  const std::vector<std::uint64_t> seeds{3, 7, 11, 19};
  const MagneticDipole magnet = testing::magnetBesidePath(testing::shapeInstrument(32), seconds, 300.0, 100.0, 0.15);
  std::printf("a magnet of 0.15 A m^2 100 mm beside the path (32 sensors), against the same run without it\n");
  std::printf("| seed | strongest field uT | replay rms | replay tip rms | live rms | live tip rms |\n|---|---|---|---|---|---|\n");
  for (std::uint64_t seed : seeds)
    for (const bool with : {false, true}) {
      const testing::ShapeScenario s = testing::makeMagnetScenario(32, seconds, seed, with ? std::vector<MagneticDipole>{magnet} : std::vector<MagneticDipole>{});
      std::printf("| %llu %s | %.0f |", static_cast<unsigned long long>(seed), with ? "magnet" : "none", strongestField_uT(s));
      for (const double look_ahead_s : {10.0, 0.0}) {
        ShapePipelineSettings settings;
        settings.every_s = 0.5;
        settings.look_ahead_s = look_ahead_s;
        const ShapeError e = compareWithTruth(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings), s.truth.centrelines);
        std::printf(" %.2f | %.2f |", e.rms_mm, e.tip_rms_mm);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
}

// The loop scenario (simulate --loop-bulge-mm 34): the path from 200 to 420 mm bulging 34 mm
// sideways (44 mm longer at the peak) from 1/3 to 0.48 of the run and relaxing to half by 0.75
// of it; every seed, replay and live, with and without the handle twisted; then the same seeds
// without the loop, for events that should not be there.
void loopRows(double seconds, bool tip_sensor) {
  const LoopFormation loop{200.0, 420.0, 34.0, seconds / 3.0, 0.48 * seconds, 0.75 * seconds, 0.5};
  const InstrumentConfig instrument = testing::shapeInstrument(32, tip_sensor);
  const auto truth = makeLoopFormingInsertionScenario(testing::demoInsertion(instrument, seconds), instrument, seconds, loop);
  std::printf("a loop forming (the path from 200 to 420 mm bulging %.0f mm, %.1f mm longer at the peak, between %.0f and "
              "%.0f s, relaxing to half by %.0f s), 32 sensors%s, smooth; the loop event from the live shapes every 0.5 s\n",
              loop.bulge_mm, truth->extraLength_mm(loop.peak_s), loop.start_s, loop.peak_s, loop.relaxed_s,
              tip_sensor ? " (the last at the tip)" : " (the last 25 mm before the tip)");
  std::printf("| seed | twist | replay rms | replay tip rms | replay max | live rms | live tip rms | live max | live tip max "
              "| reported (true lag) | began | lag error rms / max |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (bool twist : {false, true})
    for (std::uint64_t seed : {3, 7, 11, 19}) {
      const testing::ShapeScenario s = testing::makeLoopScenario(32, seconds, seed, loop, twist, tip_sensor);
      ShapeError e[2];
      testing::LoopEventCheck events;
      for (int replay = 0; replay < 2; ++replay) {
        ShapePipelineSettings settings;
        settings.every_s = 0.5;
        settings.look_ahead_s = replay ? 10.0 : 0.0;
        const std::vector<TimedShape> shapes = reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings);
        e[replay] = compareWithTruth(shapes, s.truth.centrelines);
        if (!replay) events = testing::checkLoopEvents(shapes, s.instrument, s.loop.get());
      }
      std::printf("| %2d | %-3s | %.2f | %.2f | %.1f | %.2f | %.2f | %.1f | %.1f | %.1f s (%.1f mm) | %.1f s | %.1f / %.1f mm |\n",
                  static_cast<int>(seed), twist ? "yes" : "no", e[1].rms_mm, e[1].tip_rms_mm, e[1].max_mm, e[0].rms_mm,
                  e[0].tip_rms_mm, e[0].max_mm, e[0].tip_max_mm, events.reported_s, truth->tipLag_mm(events.reported_s),
                  events.began_s, events.lag_rms_mm, events.lag_max_mm);
      std::fflush(stdout);
    }
  std::printf("loop events without the loop (live, every 0.5 s), seeds 3, 7, 11, 19 plain and twisted:");
  for (bool twist : {false, true})
    for (std::uint64_t seed : {3, 7, 11, 19}) {
      const testing::ShapeScenario s = testing::makeShapeScenario(32, seconds, seed, true, {}, twist, std::nan(""), tip_sensor);
      ShapePipelineSettings settings;
      settings.every_s = 0.5;
      std::printf(" %d", testing::checkLoopEvents(reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings), s.instrument, nullptr).events);
      std::fflush(stdout);
    }
  std::printf("\n");
}

void accuracyTable(double seconds) {
  std::printf("Shape accuracy, simulated insertion of %.0f s (seed 7), errors at equal arc against the truth\n", seconds);
  std::printf("smooth: with the path memory (the past: what a live view gets); smooth+10s: the memory also holds the\n"
              "next 10 s (a recording's replay); 'now': this instant's sensors only. orient.: AHRS (calibrated\n"
              "ICM-20948-class sensors) or the simulator's true orientations\n");
  std::printf("| sensors    | method     | orient. | rms mm   | max mm   | tip rms  | tip max  | times | run s  |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  std::function<void()> loops;
  for (int sensors : {32, 16, 8}) {
    const testing::ShapeScenario s = testing::makeShapeScenario(sensors, seconds, 7);
    for (ShapeMethod method : {ShapeMethod::kSmooth, ShapeMethod::kArcs, ShapeMethod::kLinks, ShapeMethod::kPaper}) {
      if (method == ShapeMethod::kSmooth) lookAheadRow(s);
      for (bool memory : {true, false}) {
        if (!memory && method != ShapeMethod::kSmooth) continue;
        ShapePipelineSettings settings;
        settings.method = method;
        settings.every_s = 0.5;
        settings.path_memory = memory;
        const auto start = std::chrono::steady_clock::now();
        const std::vector<TimedShape> shapes = reconstructShapes(s.instrument, s.calibrated, s.tracked_base, settings);
        const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::string name = shapeMethodName(method) + (memory || method != ShapeMethod::kSmooth ? "" : " now");
        printRow(s.instrument, name.c_str(), "AHRS", compareWithTruth(shapes, s.truth.centrelines), run_s);
        if (sensors == 32 && memory && method == ShapeMethod::kSmooth) loops = [shapes, truth = s.truth.centrelines] {
          printLoopAgreement(shapes, truth);
        };
      }
      // One instant's true orientations (no memory): what the method itself costs.
      if (method != ShapeMethod::kPaper)
        printRow(s.instrument, (shapeMethodName(method) + " now").c_str(), "true", floorWithTrueOrientations(s, method), 0.0);
    }
    std::fflush(stdout);
  }
  if (loops) loops();
  deformingPathRows(seconds);
  loopRows(seconds, false);
  seedSpreadRows(seconds, {32, 16, 8}, false);
  seedSpreadRows(seconds, {32, 16, 8}, true);
  seedSpreadRows(seconds, {32}, true, -65.0);
}

void BM_Reconstruct32(benchmark::State& state) {
  static const testing::ShapeScenario s = testing::makeShapeScenario(32, 20.0, 7, false);
  const ShapeMethod method = static_cast<ShapeMethod>(state.range(0));
  const ShapeReconstructor reconstructor(s.instrument, method);
  const size_t sensors = s.instrument.sensors.size(), n = 1500;
  std::vector<Eigen::Quaterniond> q;
  for (size_t i = 0; i < sensors; ++i) q.push_back(s.truth.poses[n * sensors + i].sensor_to_world.orientation);
  for (auto _ : state) benchmark::DoNotOptimize(reconstructor.reconstruct(s.truth.base_poses[n].second, q));
  state.SetLabel(shapeMethodName(method));
}
// `smooth` with the path memory full between the sensors (a tangent every 5 mm): factorised anew.
void BM_Reconstruct32WithMemory(benchmark::State& state) {
  static const testing::ShapeScenario s = testing::makeShapeScenario(32, 20.0, 7, false);
  const ShapeReconstructor reconstructor(s.instrument, ShapeMethod::kSmooth);
  const size_t sensors = s.instrument.sensors.size(), n = 1500;
  std::vector<Eigen::Quaterniond> q;
  for (size_t i = 0; i < sensors; ++i) q.push_back(s.truth.poses[n * sensors + i].sensor_to_world.orientation);
  const std::vector<Eigen::Vector3d> t = reconstructor.tangents(q);
  std::vector<WeightedTangent> memory;
  for (double arc = 0.0; arc <= s.instrument.length_mm; arc += 5.0) memory.push_back({arc, t[std::min<size_t>(31, arc / 50.0)], 1.0});
  for (auto _ : state) benchmark::DoNotOptimize(reconstructor.reconstruct(s.truth.base_poses[n].second, q, memory));
}
BENCHMARK(BM_Reconstruct32WithMemory)->Unit(benchmark::kMicrosecond);

// Following 32 sensors' slips (core/shape/path_slip.h) and writing the lumen atlas: what every
// sample adds to the live path memory's work.
void BM_SlipUpdate32(benchmark::State& state) {
  static const testing::ShapeScenario s = testing::makeShapeScenario(32, 20.0, 7, false);
  const std::vector<double> arcs = s.instrument.sensorArcs_mm();
  const size_t sensors = arcs.size(), n = 1500;
  LumenAtlas atlas;
  for (double place = -1600.0; place <= 1600.0; place += 1.0) atlas.observe(0.0, {place}, {Eigen::Vector3d(std::cos(place / 60.0), std::sin(place / 60.0), 0.0)});
  std::vector<Eigen::Vector3d> tangents;
  for (size_t i = 0; i < sensors; ++i) tangents.push_back(s.truth.poses[n * sensors + i].sensor_to_world.orientation * Eigen::Vector3d::UnitX());
  PathSlip slip;
  std::vector<double> places(sensors);
  for (auto _ : state) {
    const std::vector<double>& slips = slip.update(atlas, 400.0, arcs, tangents);
    for (size_t i = 0; i < sensors; ++i) places[i] = arcs[i] + 400.0 - slips[i];
    atlas.observe(1.0, places, tangents);
  }
}
BENCHMARK(BM_SlipUpdate32)->Unit(benchmark::kMicrosecond);

// The paper's spline through 32 sensor positions (the baseline's per-instant cost; its trajectories
// are integrated sample by sample besides).
void BM_PaperSpline32(benchmark::State& state) {
  static const testing::ShapeScenario s = testing::makeShapeScenario(32, 20.0, 7, false);
  const size_t sensors = s.instrument.sensors.size(), n = 1500;
  std::vector<Eigen::Vector3d> positions;
  for (size_t i = 0; i < sensors; ++i) positions.push_back(s.truth.poses[n * sensors + i].sensor_to_world.position_mm);
  const Pose base = s.truth.base_poses[n].second;
  const std::vector<double> arcs = s.instrument.sensorArcs_mm();
  for (auto _ : state)
    benchmark::DoNotOptimize(splineCentreline(base.position_mm, base.orientation * Eigen::Vector3d::UnitY(), arcs,
                                              positions, s.instrument.length_mm, 10.0));
}
BENCHMARK(BM_PaperSpline32)->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_Reconstruct32)->Arg(static_cast<int>(ShapeMethod::kSmooth))->Arg(static_cast<int>(ShapeMethod::kArcs))
    ->Arg(static_cast<int>(ShapeMethod::kLinks))->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  double seconds = 120.0;
  bool table = true, seeds_only = false, loops_only = false, magnet_only = false, tip_sensor = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-table") == 0) table = false;
    if (std::strcmp(argv[i], "--seeds-only") == 0) seeds_only = true;  // the 32-sensor seed rows, with and without twist
    if (std::strcmp(argv[i], "--loops-only") == 0) loops_only = true;
    if (std::strcmp(argv[i], "--tip-sensor") == 0) tip_sensor = true;  // --loops-only with the last sensor at the tip
    if (std::strcmp(argv[i], "--magnet-only") == 0) magnet_only = true;  // the magnet beside the path, with and without  // the loop rows and the 32-sensor no-loop rows
    if (std::strncmp(argv[i], "--seconds=", 10) == 0) seconds = std::atof(argv[i] + 10);
  }
  if (magnet_only) {
    magnetRows(seconds);
    return 0;
  }
  if (loops_only) {
    loopRows(seconds, tip_sensor);
    seedSpreadRows(seconds, {32}, false, std::nan(""), tip_sensor);
    return 0;
  }
  if (seeds_only) {
    seedSpreadRows(seconds, {32}, false);
    seedSpreadRows(seconds, {32}, true);
    seedSpreadRows(seconds, {32}, true, -65.0);
    return 0;
  }
  if (table) accuracyTable(seconds);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
