#include "io/igtl/igtl_header.h"

#include <array>

#include "io/files/text_format.h"

namespace flexnav {

namespace {

constexpr std::size_t kTypeBytes = 12, kNameBytes = 20;
constexpr std::uint64_t kTrackingElementBytes = 70;  // name char[20], type, reserved, 12 floats
constexpr std::uint64_t kPolyDataBytesPerPoint = 20;  // xyz, its index in the line, its ArcLength
constexpr std::uint64_t kPolyDataFixedBytes = 1024;   // the counts, the line's length, the attribute's header and name
constexpr std::uint64_t kStatusFixedBytes = 30;       // code, subcode, error name
constexpr std::uint64_t kMaxStatusTextBytes = 4096;

// The characters up to the first NUL; false when one of them is below `lowest` or DEL.
bool paddedText(const std::uint8_t* bytes, std::size_t size, unsigned char lowest, unsigned char highest, std::string& text) {
  text.clear();
  for (std::size_t i = 0; i < size && bytes[i] != 0; ++i) {
    if (bytes[i] < lowest || bytes[i] > highest || bytes[i] == 0x7f) return false;
    text.push_back(static_cast<char>(bytes[i]));
  }
  return true;
}

constexpr std::array<std::uint64_t, 256> crcTable() {
  constexpr std::uint64_t kPolynomial = 0x42F0E1EBA9EA3693ULL;
  std::array<std::uint64_t, 256> table{};
  for (std::uint64_t i = 0; i < 256; ++i) {
    std::uint64_t crc = i << 56;
    for (int bit = 0; bit < 8; ++bit) crc = crc & (1ULL << 63) ? crc << 1 ^ kPolynomial : crc << 1;
    table[i] = crc;
  }
  return table;
}

bool startsWith(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

std::uint64_t igtlBigEndian(const std::uint8_t* bytes, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = value << 8 | bytes[i];
  return value;
}

std::string parseIgtlHeader(const std::uint8_t* bytes, IgtlHeader& header) {
  header.version = static_cast<std::uint16_t>(igtlBigEndian(bytes, 2));
  if (header.version != 1 && header.version != 2)
    return formatted("header version %u (OpenIGTLink has 1 and 2)", static_cast<unsigned>(header.version));
  if (!paddedText(bytes + 2, kTypeBytes, 0x21, 0x7e, header.type) || header.type.empty())
    return "a message type that is not ASCII text";
  if (!paddedText(bytes + 2 + kTypeBytes, kNameBytes, 0x20, 0xff, header.name))
    return "a device name with control characters";
  header.timestamp = igtlBigEndian(bytes + 34, 8);
  header.body_bytes = igtlBigEndian(bytes + 42, 8);
  header.crc = igtlBigEndian(bytes + 50, 8);
  return "";
}

double igtlTimestamp_s(std::uint64_t timestamp) {
  return static_cast<double>(timestamp >> 32) + static_cast<double>(timestamp & 0xFFFFFFFFULL) / 4294967296.0;
}

std::uint64_t igtlCrc64(const std::uint8_t* data, std::size_t size, std::uint64_t crc) {
  static constexpr std::array<std::uint64_t, 256> kTable = crcTable();
  for (std::size_t i = 0; i < size; ++i) crc = kTable[(crc >> 56 ^ data[i]) & 0xff] ^ crc << 8;
  return crc;
}

IgtlBodyBounds igtlBodyBounds(const std::string& type, std::uint64_t otherwise) {
  if (type == "TRANSFORM") return {48, 48};  // a 3x4 float matrix
  if (startsWith(type, "GET_") || startsWith(type, "STP_")) return {0, 0};  // queries and stops have no body
  if (type == "STT_TDATA") return {0, 36};  // resolution, coordinate name char[32]
  if (type == "TDATA") return {0, kTrackingElementBytes * kIgtlMaxTrackingElements};
  if (type == "POLYDATA") return {40, kPolyDataFixedBytes + kPolyDataBytesPerPoint * kIgtlMaxCentrelinePoints};
  if (type == "STATUS") return {kStatusFixedBytes, kStatusFixedBytes + kMaxStatusTextBytes};
  return {0, otherwise};
}

std::string checkIgtlBodySize(const IgtlHeader& header, const IgtlBodyBounds& bounds) {
  const bool v2 = header.version == 2;
  const std::uint64_t min = bounds.min_bytes + (v2 ? kIgtlExtendedHeaderBytes : 0);
  const std::uint64_t max = bounds.max_bytes + (v2 ? kIgtlMaxV2ExtraBytes : 0);
  if (header.body_bytes >= min && header.body_bytes <= max) return "";
  return formatted("a %s body of %llu bytes (header version %u allows %llu to %llu)", header.type.c_str(),
                   static_cast<unsigned long long>(header.body_bytes), static_cast<unsigned>(header.version),
                   static_cast<unsigned long long>(min), static_cast<unsigned long long>(max));
}

}  // namespace flexnav
