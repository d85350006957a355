// libFuzzer target for the CSV table and the sample readers on it (the IMU chain that `shape` and
// `calibrate --chain` read, the nine-axis layout of `orient`, the triads of `calibrate`): any text
// parses or is refused with one clean line, and every value read back is finite and within the
// sample limits. See fuzz_frame_decoder.cpp for how to run.
#include <cstddef>
#include <cstdint>

#include "io/files/csv_table.h"
#include "io/files/imu_csv.h"
#include "io/files/orientation_csv.h"
#include "io/files/sample_limits.h"
#include "tests/fuzz/fuzz_support.h"

using namespace flexnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectCleanOutcome(data, size, [&] {
    const CsvTable table = CsvTable::parse(text, "fuzz.csv");
    fuzz::expectCleanOutcome(data, size, [&] {
      for (const auto& [id, samples] : readImuChain(table))
        for (const ImuSample& s : samples)
          if (id < 0 || !(s.accel_mps2.cwiseAbs().maxCoeff() <= kMaxAccelMps2)) __builtin_trap();
    });
    fuzz::expectCleanOutcome(data, size, [&] {
      for (const ImuSample& s : readNineAxis(table))
        if (!(s.gyro_radps.cwiseAbs().maxCoeff() <= kMaxGyroRadps)) __builtin_trap();
    });
    fuzz::expectCleanOutcome(data, size, [&] {
      for (const auto& v : readTriads(table, {"ax", "ay", "az"}))
        if (!v.allFinite()) __builtin_trap();
    });
  });
  return 0;
}
