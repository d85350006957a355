// Orientation speed: one 9-axis AHRS update against the paper's eq. 3-4 step, on a BROAD excerpt
// replayed in a loop. One core.
#include <benchmark/benchmark.h>

#include "core/orientation/ahrs.h"
#include "core/orientation/orientation_paper.h"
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

}  // namespace

BENCHMARK(BM_AhrsUpdate);
BENCHMARK(BM_PaperStep);
BENCHMARK_MAIN();
