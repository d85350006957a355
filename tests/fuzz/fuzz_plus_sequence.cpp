// libFuzzer target for PLUS sequence files (.seq.mha, import-mha): any text is read or refused with
// one clean line; a sequence that is read has one entry per frame in every track, increasing
// timestamps and finite matrices. See fuzz_frame_decoder.cpp for how to run.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/files/plus_sequence.h"
#include "tests/fuzz/fuzz_support.h"

using namespace flexnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzz::expectCleanOutcome(data, size, [&] {
    const PlusSequence s = parsePlusSequence(text, "fuzz.seq.mha");
    for (size_t n = 1; n < s.timestamps_s.size(); ++n)
      if (!(s.timestamps_s[n] > s.timestamps_s[n - 1])) __builtin_trap();
    for (const auto& [name, track] : s.transforms) {
      if (track.size() != s.timestamps_s.size()) __builtin_trap();
      for (const auto& m : track)
        if (m && !m->allFinite()) __builtin_trap();
    }
  });
  return 0;
}
