// Orientation speed: one 9-axis AHRS update against the paper's eq. 3-4 step, on a BROAD excerpt
// replayed in a loop; the replay smoother over the whole excerpt, as a multiple of real time for a
// 32-sensor chain at 100 Hz (3200 samples a second). One core. First, the slow-rotation suite's errors (docs/orientation.md).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "core/orientation/ahrs.h"
#include "core/orientation/orientation_paper.h"
#include "core/orientation/orientation_smoother.h"
#include "tests/core/orientation/slow_rotation_suite.h"
#include "io/files/orientation_csv.h"

namespace {

const std::vector<flexnav::ImuSample>& samples() {
  static const std::vector<flexnav::ImuSample> s = flexnav::readNineAxis(
      flexnav::CsvTable::read(std::string(FLEXNAV_SOURCE_DIR) + "/tests/data/broad/01_undisturbed_slow_rotation_A.csv"));
  return s;
}

void BM_AhrsUpdate(benchmark::State& state) {
  const auto& s = samples();
  flexnav::Ahrs ahrs;
  size_t i = 0;
  for (auto _ : state) {
    ahrs.update(s[i].gyro_radps, s[i].accel_mps2, s[i].mag_uT, 0.0035);
    benchmark::DoNotOptimize(ahrs);
    i = (i + 1) % s.size();
  }
}

void BM_PaperStep(benchmark::State& state) {
  const auto& s = samples();
  Eigen::Matrix3d o = Eigen::Matrix3d::Identity();
  size_t i = 0;
  for (auto _ : state) {
    o = flexnav::paperStep(o, s[i].gyro_radps, 0.0035);
    benchmark::DoNotOptimize(o);
    i = (i + 1) % s.size();
  }
}

void BM_SmootherWholeExcerpt(benchmark::State& state) {
  const auto& s = samples();
  for (auto _ : state) benchmark::DoNotOptimize(flexnav::smoothedOrientations(s));
  const double n = static_cast<double>(s.size());
  state.counters["ns_per_sample"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["x_real_time_32x100Hz"] = benchmark::Counter(n / 3200.0, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_AhrsUpdate);
BENCHMARK(BM_PaperStep);
BENCHMARK(BM_SmootherWholeExcerpt)->Unit(benchmark::kMillisecond);
int main(int argc, char** argv) {
  std::printf("slow-rotation suite, AHRS error after 3 s (deg): max / rms\n| case | clean | datasheet noise + 0.3 deg/s bias |\n|---|---|---|\n");
  const auto clean = flexnav::testing::runSlowRotationSuite(flexnav::SensorNoise{});
  const auto noise = flexnav::testing::runSlowRotationSuite(flexnav::testing::datasheetNoiseAndBias());
  for (size_t i = 0; i < clean.size(); ++i)
    std::printf("| %s | %.2f / %.2f | %.2f / %.2f |\n", clean[i].name.c_str(), clean[i].max_deg, clean[i].rms_deg,
                noise[i].max_deg, noise[i].rms_deg);
  std::printf("| worst | %.2f | %.2f |\n\n", flexnav::testing::worstOf(clean), flexnav::testing::worstOf(noise));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
