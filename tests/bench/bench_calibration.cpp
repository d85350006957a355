// Calibration speed: the geometric LM fits (full, paper) against the algebraic seed alone, on
// 10,000 samples of an ICM-20948-class accelerometer; one sensor's whole calibration from a
// simulated 60 s tumble, and its gyroscope alignment alone. One core (Ceres num_threads = 1).
#include <benchmark/benchmark.h>

#include <random>

#include "core/calibration/chain_calibration.h"
#include "core/calibration/still_detector.h"
#include "core/calibration/triad_calibration.h"
#include "core/common/units.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"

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

const std::vector<flexnav::ImuSample>& tumbleOfOneSensor() {
  static const std::vector<flexnav::ImuSample> samples = [] {
    const flexnav::InstrumentConfig scope = flexnav::makeUniformChain("chain", 600.0, 10.0, 1, 100.0, 50.0);
    flexnav::SimulationSettings settings;
    settings.seed = 21;
    return flexnav::simulateChain(*flexnav::makeCalibrationScenario(scope, 60.0, 21), scope, settings).imu;
  }();
  return samples;
}

void BM_SensorCalibration60s(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(flexnav::calibrateSensor(tumbleOfOneSensor(), flexnav::kStandardGravity_mps2, 25));
  state.SetItemsProcessed(state.iterations() * tumbleOfOneSensor().size());
}

void BM_GyroAlignment60s(benchmark::State& state) {
  const auto& samples = tumbleOfOneSensor();
  const flexnav::SensorCalibrationReport r = flexnav::calibrateSensor(samples, flexnav::kStandardGravity_mps2, 25);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> rates, accel, mag, raw_accel;
  for (const flexnav::ImuSample& s : samples) {
    t.push_back(s.t_s);
    rates.push_back(s.gyro_radps - r.gyro.bias_radps);
    accel.push_back(r.accel.calibration.apply(s.accel_mps2));
    mag.push_back(r.mag.calibration.apply(s.mag_uT));
    raw_accel.push_back(s.accel_mps2);
  }
  const std::vector<bool> still = flexnav::detectStill(raw_accel);
  for (auto _ : state) benchmark::DoNotOptimize(flexnav::alignGyroscope(t, rates, accel, mag, still));
  state.SetItemsProcessed(state.iterations() * samples.size());
}

BENCHMARK(BM_SensorCalibration60s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GyroAlignment60s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullFit)->Arg(10000)->Arg(51000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperFit)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlgebraicFullSeed)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
