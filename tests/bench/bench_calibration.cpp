// Calibration speed: the geometric LM fits (full, paper) against the algebraic seed alone, on
// 10,000 samples of an ICM-20948-class accelerometer. One core (Ceres num_threads = 1).
#include <benchmark/benchmark.h>

#include <random>

#include "core/calibration/triad_calibration.h"
#include "core/common/units.h"

namespace {

std::vector<Eigen::Vector3d> samples(int count) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix3d distortion;
  distortion << 1.004, 0.015, -0.012, -0.018, 0.996, 0.02, 0.01, -0.016, 1.003;
  const Eigen::Vector3d offset(0.21, -0.17, 0.24);
  std::vector<Eigen::Vector3d> raw;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    raw.push_back(distortion * (flexnav::kStandardGravity_mps2 * d) + offset + 0.0226 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
  }
  return raw;
}

void fit(benchmark::State& state, flexnav::EllipsoidModel model, bool static_only) {
  const std::vector<Eigen::Vector3d> raw = samples(static_cast<int>(state.range(0)));
  flexnav::TriadCalibrationSettings settings;
  settings.model = model;
  settings.reference_norm = flexnav::kStandardGravity_mps2;
  settings.static_only = static_only;
  for (auto _ : state) benchmark::DoNotOptimize(flexnav::calibrateTriad(raw, settings));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_FullFit(benchmark::State& state) { fit(state, flexnav::EllipsoidModel::kFull, false); }
void BM_PaperFit(benchmark::State& state) { fit(state, flexnav::EllipsoidModel::kPaper, false); }
void BM_AlgebraicFullSeed(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> raw = samples(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(flexnav::fitEllipsoidAlgebraic(raw, flexnav::EllipsoidModel::kFull, flexnav::kStandardGravity_mps2));
}

}  // namespace

BENCHMARK(BM_FullFit)->Arg(10000)->Arg(51000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperFit)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlgebraicFullSeed)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
