// libFuzzer target for FlexNav's JSON files: the first byte picks the reader (instrument config,
// chain calibration, triad calibration, transform, planned path), the rest is the file. Any text
// is read or refused with one clean line; what is read is finite. See fuzz_frame_decoder.cpp for
// how to run.
#include <cstddef>
#include <cstdint>

#include "io/files/calibration_json.h"
#include "io/files/instrument_json.h"
#include "io/files/path_json.h"
#include "io/files/transform_json.h"
#include "tests/fuzz/fuzz_support.h"

using namespace flexnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 5) {
    case 0:
      fuzz::expectCleanOutcome(data, size, [&] { parseInstrumentJson(text, "fuzz.json"); });
      break;
    case 1:
      fuzz::expectCleanOutcome(data, size, [&] {
        for (const auto& [id, c] : parseChainCalibration(text, "fuzz.json"))
          if (!c.accel.matrix.allFinite() || !c.mag.offset.allFinite()) __builtin_trap();
      });
      break;
    case 2: {
      const std::string path = fuzz::scratchFile(data + 1, size - 1, ".json");
      fuzz::expectCleanOutcome(data, size, [&] { readTriadCalibration(path); });
      break;
    }
    case 3: {
      const std::string path = fuzz::scratchFile(data + 1, size - 1, ".json");
      fuzz::expectCleanOutcome(data, size, [&] {
        if (!readTransformJson(path).allFinite()) __builtin_trap();
      });
      break;
    }
    default: {
      const std::string path = fuzz::scratchFile(data + 1, size - 1, ".json");
      fuzz::expectCleanOutcome(data, size, [&] { readPathJson(path); });
    }
  }
  return 0;
}
