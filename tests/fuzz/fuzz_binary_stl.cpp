// libFuzzer target for the binary STL reader (io/files/binary_stl): the input, cut to whole
// triangles and given the count that fits, is a mesh whose triangles index its points, or is
// refused with one clean line. See fuzz_frame_decoder.cpp for how to run.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "io/files/binary_stl.h"
#include "tests/fuzz/fuzz_support.h"

using namespace flexnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 84) return 0;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::uint32_t count = static_cast<std::uint32_t>((size - 84) / 50);
  bytes.resize(84 + 50 * static_cast<std::size_t>(count));
  std::memcpy(&bytes[80], &count, 4);
  if (!isBinaryStl(bytes)) __builtin_trap();
  fuzz::expectCleanOutcome(data, size, [&] {
    const TriangleMesh mesh = parseBinaryStl(bytes, "fuzz.stl");
    for (const auto& t : mesh.triangles)
      for (const unsigned i : t)
        if (i >= mesh.points.size()) __builtin_trap();
  });
  return 0;
}
