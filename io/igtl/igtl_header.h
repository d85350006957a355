#pragma once
// The 58-byte OpenIGTLink header, read by FlexNav itself (big-endian: version u16, type char[12],
// name char[20], timestamp u64, body size u64, CRC-64 u64 of the body), and the bounds a body
// of each type must keep, so that no read trusts a peer's size before it is checked. The
// library's own header class keeps the body size in an int (0xFFFFFFC6 became -58).
#include <cstddef>
#include <cstdint>
#include <string>

namespace flexnav {

constexpr std::size_t kIgtlHeaderBytes = 58;
/// Header version 2 (OpenIGTLink 3) bodies start with an extended header of at least 12 bytes
/// and end with metadata: what a v2 body may hold beyond the v1 content.
constexpr std::size_t kIgtlExtendedHeaderBytes = 12;
constexpr std::size_t kIgtlMaxV2ExtraBytes = 4096;

struct IgtlHeader {
  std::uint16_t version = 0;  // 1, or 2 with an extended header in the body
  std::string type;           // e.g. TRANSFORM
  std::string name;           // the device name, may be empty (GET_ queries)
  std::uint64_t timestamp = 0;  // seconds since 1970 in the high 32 bits, a binary fraction in the low
  std::uint64_t body_bytes = 0;
  std::uint64_t crc = 0;
};

/// `bytes`: 58 of them. Empty when they are a header FlexNav takes, else why not: a version other
/// than 1 or 2, an empty or unprintable type, a name with control characters.
std::string parseIgtlHeader(const std::uint8_t* bytes, IgtlHeader& header);

/// `count` bytes (at most 8) as one big-endian unsigned number.
std::uint64_t igtlBigEndian(const std::uint8_t* bytes, int count);

/// The header's time stamp in seconds since 1970.
double igtlTimestamp_s(std::uint64_t timestamp);

/// OpenIGTLink's CRC-64 (ECMA-182, as igtl_util's crc64), continued from `crc` (0 to start).
std::uint64_t igtlCrc64(const std::uint8_t* data, std::size_t size, std::uint64_t crc);

/// The content bytes a message of `type` may have (the whole v1 body), where OpenIGTLink fixes
/// or FlexNav bounds them.
struct IgtlBodyBounds {
  std::uint64_t min_bytes = 0, max_bytes = 0;
};
constexpr std::size_t kIgtlMaxCentrelinePoints = 10000;  // 1000 sensors, 10 points between each two
constexpr std::size_t kIgtlMaxTrackingElements = 1000;
/// `otherwise`: the bound of a type not named here (0 up to it).
IgtlBodyBounds igtlBodyBounds(const std::string& type, std::uint64_t otherwise);

/// Empty when a body of `body_bytes` fits `bounds` under the header's version, else why not.
std::string checkIgtlBodySize(const IgtlHeader& header, const IgtlBodyBounds& bounds);

}  // namespace flexnav
