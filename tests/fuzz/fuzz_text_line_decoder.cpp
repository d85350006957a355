// libFuzzer target for the text line mode: any bytes, fed in arbitrary pieces, must never crash
// the decoder, make it hold more than one maximal line, or let a frame through that the protocol
// forbids; and a clean line appended after them must still decode (ASan/UBSan catch the rest).
// Build with clang:
//   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DFLEXNAV_FUZZ=ON -DFLEXNAV_WITH_VTK=OFF
//   cmake --build build-fuzz --target fuzz_text_line_decoder
//   mkdir -p /tmp/corpus && build-fuzz/bin/fuzz_text_line_decoder /tmp/corpus tests/fuzz/corpus_text_line_decoder -max_total_time=60
// (new inputs go to the first folder; the committed seeds: hand-made lines, then 60 s of fuzzing,
// minimised with -merge=1 -use_counters=0 to one input per coverage edge)
#include <cstddef>
#include <cstdint>

#include "flexnav_text_line.h"
#include "io/protocol/text_line_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flexnav::TextLineDecoder decoder;
  // The first byte chooses the piece size, so that lines are split at every possible place.
  const std::size_t piece = size > 0 ? 1 + data[0] % 64 : 1;
  for (std::size_t offset = 0; offset < size; offset += piece) {
    const std::size_t n = offset + piece <= size ? piece : size - offset;
    for (const auto& frame : decoder.push(data + offset, n))
      if (frame.sensors.empty() || frame.sensors.size() > FLEXNAV_MAX_SENSORS) __builtin_trap();
    if (decoder.bufferedBytes() >= FLEXNAV_TEXT_LINE_MAX_BYTES) __builtin_trap();
  }
  // Whatever came before, a '$' starts afresh: a sound line after it decodes, or is read whole and
  // refused by the stream's continuity (another sensor count than the frames before, a time back
  // or a leap: io/protocol/frame_continuity.h), counted once.
  const std::int16_t samples[9] = {-32768, 32767, 0, 1, -1, 2, -2, 3, -3};
  char line[FLEXNAV_TEXT_LINE_BYTES(1) + 1];
  const std::size_t length = flexnav_encode_text_line(line, sizeof line, 7, 7000, 1, samples);
  const flexnav::DecoderStats before = decoder.stats();
  const auto after = decoder.push(reinterpret_cast<const std::uint8_t*>(line), length);
  const flexnav::DecoderStats& now = decoder.stats();
  if (after.size() + (now.refused() - before.refused()) != 1) __builtin_trap();
  if (!after.empty() && (after[0].sensors[0][0] != -32768 || after[0].sensors[0][1] != 32767)) __builtin_trap();
  return 0;
}
