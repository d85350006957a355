// The firmware on the host: one 32-sensor binary frame encoded (against one text line of the
// same counts, the baseline), and the example firmware's tick on a simulated board of 32
// ICM-20948s (32 burst reads through the simulated SPI, the encode, the UART write).
#include <benchmark/benchmark.h>

#include <vector>

#include "flexnav_example.h"
#include "flexnav_frame.h"
#include "flexnav_text_line.h"
#include "simulated_board.h"

namespace {

constexpr int kSensors = 32;

std::vector<int16_t> chainCounts() {
  std::vector<int16_t> counts;
  for (int s = 0; s < kSensors; ++s)
    for (int16_t c : flexnav::wireCountsOf(flexnav::sweptCounts(0, s))) counts.push_back(c);
  return counts;
}

void BM_EncodeFrame32(benchmark::State& state) {
  const std::vector<int16_t> counts = chainCounts();
  uint8_t frame[FLEXNAV_FRAME_BYTES(kSensors)];
  uint16_t sequence = 0;
  for (auto _ : state) {
    ++sequence;
    benchmark::DoNotOptimize(flexnav_encode_frame(frame, sizeof frame, sequence, 5000u * sequence, kSensors, counts.data()));
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(sizeof frame));
}

void BM_EncodeTextLine32Baseline(benchmark::State& state) {
  const std::vector<int16_t> counts = chainCounts();
  char line[FLEXNAV_TEXT_LINE_BYTES(kSensors) + 1];
  uint16_t sequence = 0;
  size_t length = 0;
  for (auto _ : state) {
    ++sequence;
    benchmark::DoNotOptimize(length = flexnav_encode_text_line(line, sizeof line, sequence, 5000u * sequence, kSensors, counts.data()));
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(length));
}

void BM_ExampleTick32(benchmark::State& state) {
  flexnav::SimulatedBoard board(kSensors);
  flexnav_example fw;
  flexnav_example_config config = flexnav_example_default_config(kSensors);
  if (flexnav_example_setup(&fw, &config) != FLEXNAV_EXAMPLE_OK) state.SkipWithError("set-up failed");
  board.allowTicks(1);
  board.startTick(fw.period_us);
  board.waitTick();  // every chip holds a sample
  board.uart.reserve(FLEXNAV_MAX_FRAME_BYTES);
  const long setup_bytes = board.spi_bytes;
  for (auto _ : state) {
    board.uart.clear();
    benchmark::DoNotOptimize(flexnav_example_tick(&fw));
  }
  state.counters["spi_bytes_per_tick"] = static_cast<double>(board.spi_bytes - setup_bytes) / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(BM_EncodeFrame32);
BENCHMARK(BM_EncodeTextLine32Baseline);
BENCHMARK(BM_ExampleTick32);

BENCHMARK_MAIN();
