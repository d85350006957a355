#pragma once
// What every parser's fuzz target asserts beyond "no crash" (ASan/UBSan catch memory errors and
// undefined behaviour): a bad input ends in a std::exception whose text is one printable line in
// FlexNav's words, never a library's (nlohmann's "[json.exception...") and never empty. (Quoted
// input is escaped: an input that itself holds "[json.exception" may be quoted.)
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

namespace flexnav::fuzz {

inline void checkErrorText(const std::exception& e, const std::string& input) {
  const std::string text = e.what();
  const bool control = std::any_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  const bool library = text.find("[json.exception") != std::string::npos && input.find("[json.exception") == std::string::npos;
  if (text.empty() || control || library) {
    std::fprintf(stderr, "error text not in FlexNav's words: '%s'\n", text.c_str());
    __builtin_trap();
  }
}

// Runs `parse`; any std::exception must be a clean one, anything else escapes to libFuzzer.
template <typename Parse>
void expectCleanOutcome(const std::uint8_t* data, std::size_t size, Parse&& parse) {
  try {
    parse();
  } catch (const std::exception& e) {
    checkErrorText(e, std::string(reinterpret_cast<const char*>(data), size));
  }
}

// Stream parsers: the first byte chooses the piece size (1 to 128), so that the rest is split at
// every possible place; `take(bytes, n)` gets each piece in turn.
template <typename Take>
void inPieces(const std::uint8_t* data, std::size_t size, Take&& take) {
  if (size == 0) return;
  const std::size_t piece = 1 + data[0] % 128;
  for (std::size_t offset = 1; offset < size; offset += piece) take(data + offset, std::min(piece, size - offset));
}

// The readers take paths: the input is written to a scratch file of the given extension.
inline std::string scratchFile(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::string path = "/tmp/flexnav_fuzz_" + std::to_string(::getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace flexnav::fuzz
