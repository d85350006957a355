// libFuzzer target: any bytes, fed in arbitrary pieces, must never crash the decoder or make it
// hold more than two frames (ASan/UBSan catch the rest). Build with clang:
//   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DFLEXNAV_FUZZ=ON
//   mkdir -p /tmp/corpus && build-fuzz/bin/fuzz_frame_decoder /tmp/corpus tests/fuzz/corpus_frame_decoder -max_total_time=60
// (new inputs go to the first folder; the committed seeds are a -merge=1 minimised corpus)
#include <cstddef>
#include <cstdint>

#include "io/protocol/frame_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flexnav::FrameDecoder decoder;
  // The first byte chooses the piece size, so that frames are split at every possible place.
  const std::size_t piece = size > 0 ? 1 + data[0] % 64 : 1;
  for (std::size_t offset = 0; offset < size; offset += piece) {
    const std::size_t n = offset + piece <= size ? piece : size - offset;
    for (const auto& frame : decoder.push(data + offset, n))
      if (frame.sensors.empty() || frame.sensors.size() > 64) __builtin_trap();
  }
  return 0;
}
