// How far better path memory could take the live shape while a loop forms (issue: "the shape while
// a loop forms"). The loop scenario of the shape benchmark (32 sensors, the path from 200 to 420 mm
// bulging 34 mm), live shapes every 0.5 s; each row hands the reconstruction the simulator's true
// tangents in place of some of what the path memory holds, so it gives the best any memory could
// do there:
//   memory     what the path memory holds today;
//   stretch    true where the held tangents lie in the stretch that bulges;
//   beyond     true where they lie beyond it (the lumen there did not move, the shaft slipped);
//   held       true wherever the memory holds a tangent;
//   to sensor  true every 5 mm up to the most distal sensor (a memory with no gaps);
//   to tip     true every 5 mm up to the tip (as if a sensor sat at the tip).
// Usage: flexnav_bench_loop_ceiling [--seconds=120] [--seeds=3,7,11,19]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <sstream>
#include <string>

#include "core/common/samples.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_tracker.h"
#include "tests/shape_scenario.h"

namespace {

using namespace flexnav;

enum class Oracle { kMemory, kStretch, kBeyond, kHeld, kToSensor, kToTip };
constexpr Oracle kOracles[] = {Oracle::kMemory, Oracle::kStretch, Oracle::kBeyond, Oracle::kHeld, Oracle::kToSensor, Oracle::kToTip};
const char* const kOracleNames[] = {"memory", "stretch", "beyond", "held", "to sensor", "to tip"};

Eigen::Vector3d trueTangent(const testing::ShapeScenario& s, double t_s, double arc_mm) {
  return s.motion->segmentFrames(t_s, {arc_mm}).front().orientation * Eigen::Vector3d::UnitX();
}

// What the reconstruction gets in place of the memory's tangents at this instant.
std::vector<WeightedTangent> handed(const testing::ShapeScenario& s, Oracle oracle, double t_s,
                                    const std::vector<WeightedTangent>& held) {
  const double length = s.instrument.length_mm, tip_depth = s.loop->shaftDepth_mm(t_s);
  const LoopFormation& loop = s.loop->loop();
  if (oracle == Oracle::kToSensor || oracle == Oracle::kToTip) {
    std::vector<WeightedTangent> all;
    const double until = oracle == Oracle::kToTip ? length : s.instrument.sensorArcs_mm().back();
    for (double arc = 5.0; arc <= until; arc += 5.0) all.push_back({arc, trueTangent(s, t_s, arc), 1.0});
    return all;
  }
  std::vector<WeightedTangent> changed = held;
  for (WeightedTangent& w : changed) {
    // The shaft's tip is at the current path arc tip_depth; the anatomy's place of this arc:
    const double place = s.loop->pathArcBefore_mm(t_s, tip_depth - (length - w.arc_mm));
    const bool in_stretch = place >= loop.from_mm && place <= loop.to_mm, beyond = place > loop.to_mm;
    if (oracle == Oracle::kHeld || (oracle == Oracle::kStretch && in_stretch) || (oracle == Oracle::kBeyond && beyond))
      w.tangent = trueTangent(s, t_s, w.arc_mm);
  }
  return changed;
}

std::vector<TimedShape> liveShapes(const testing::ShapeScenario& s, Oracle oracle) {
  ShapePipelineSettings settings;
  settings.every_s = 0.5;
  ShapeTracker tracker(s.instrument, settings);
  std::vector<const std::vector<ImuSample>*> chain;
  for (const SensorMount& m : s.instrument.sensors) chain.push_back(&s.calibrated.at(m.id));
  const std::vector<ImuSample>& times = *chain.front();
  std::vector<ImuSample> row(chain.size());
  std::vector<TimedShape> shapes;
  for (size_t n = 0; n < times.size(); ++n) {
    for (size_t i = 0; i < chain.size(); ++i) row[i] = (*chain[i])[n];
    const auto instant = tracker.advance(row, s.tracked_base.at(times[n].t_s), samplePeriod_s(times, n), n + 1 == times.size());
    if (!instant || !tracker.due(instant->t_s)) continue;
    shapes.push_back(tracker.shapeAt(*instant, handed(s, oracle, instant->t_s, tracker.remembered(*instant))));
  }
  return shapes;
}

std::vector<TimedShape> within(const std::vector<TimedShape>& shapes, double from_s, double to_s) {
  std::vector<TimedShape> kept;
  for (const TimedShape& shape : shapes)
    if (shape.t_s >= from_s && shape.t_s <= to_s) kept.push_back(shape);
  return kept;
}

void printCeilings(double seconds, const std::vector<std::uint64_t>& seeds) {
  const LoopFormation loop{200.0, 420.0, 34.0, seconds / 3.0, 0.48 * seconds, 0.75 * seconds, 0.5};
  std::printf("live shapes while a loop forms (32 sensors, the path from %.0f to %.0f mm bulging %.0f mm between %.0f and "
              "%.0f s), the truth's tangents handed in place of the memory's; whole run, and while the loop lasts "
              "(%.0f to %.0f s)\n", loop.from_mm, loop.to_mm, loop.bulge_mm, loop.start_s, loop.peak_s, loop.start_s, loop.relaxed_s);
  std::printf("| seed | truth where | rms mm | tip rms | max mm | loop rms | loop tip rms | loop max |\n|---|---|---|---|---|---|---|---|\n");
  for (std::uint64_t seed : seeds) {
    const testing::ShapeScenario s = testing::makeLoopScenario(32, seconds, seed, loop);
    for (Oracle oracle : kOracles) {
      const std::vector<TimedShape> shapes = liveShapes(s, oracle);
      const ShapeError all = compareWithTruth(shapes, s.truth.centrelines);
      const ShapeError during = compareWithTruth(within(shapes, loop.start_s, loop.relaxed_s), s.truth.centrelines);
      std::printf("| %2d | %-9s | %.2f | %.2f | %.1f | %.2f | %.2f | %.1f |\n", static_cast<int>(seed),
                  kOracleNames[static_cast<int>(oracle)], all.rms_mm, all.tip_rms_mm, all.max_mm, during.rms_mm,
                  during.tip_rms_mm, during.max_mm);
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    double seconds = 120.0;
    std::vector<std::uint64_t> seeds{3, 7, 11, 19};
    for (int i = 1; i < argc; ++i) {
      if (std::strncmp(argv[i], "--seconds=", 10) == 0) {
        seconds = std::strtod(argv[i] + 10, nullptr);
        if (!(seconds > 0.0)) throw std::invalid_argument(std::string("--seconds: not a positive number: ") + (argv[i] + 10));
      } else if (std::strncmp(argv[i], "--seeds=", 8) == 0) {
        seeds.clear();
        std::stringstream list(argv[i] + 8);
        for (std::string seed; std::getline(list, seed, ',');) {
          if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos)
            throw std::invalid_argument("--seeds: not a whole number: '" + seed + "'");
          seeds.push_back(std::stoull(seed));
        }
      } else {
        std::fprintf(stderr, "usage: flexnav_bench_loop_ceiling [--seconds=S] [--seeds=A,B,...]\n");
        return 2;
      }
    }
    printCeilings(seconds, seeds);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexnav_bench_loop_ceiling: error: %s\n", e.what());
    return 1;
  }
}
