// libFuzzer target for fiducial files: the first byte picks the format (.csv, .fcsv, .mrk.json),
// the rest is the file. Any text is read or refused with one clean line; a set that is read has
// one label per point, no label twice and finite points. See fuzz_frame_decoder.cpp for how to run.
#include <cstddef>
#include <cstdint>
#include <set>

#include "io/files/fiducials.h"
#include "tests/fuzz/fuzz_support.h"

using namespace flexnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".csv", ".fcsv", ".mrk.json"};
  const std::string path = fuzz::scratchFile(data + 1, size - 1, kExtensions[data[0] % 3]);
  fuzz::expectCleanOutcome(data, size, [&] {
    const FiducialSet set = readFiducials(path);
    const std::set<std::string> labels(set.labels.begin(), set.labels.end());
    if (set.labels.size() != set.points_mm.size() || labels.size() != set.labels.size()) __builtin_trap();
    for (const auto& p : set.points_mm)
      if (!p.allFinite()) __builtin_trap();
  });
  return 0;
}
