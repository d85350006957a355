#include "io/vision/image_file.h"

#include <zlib.h>

#include <cstdint>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "io/files/input_paths.h"

namespace flexnav {

namespace {

constexpr char kPngSignature[] = "\x89PNG\r\n\x1a\n";
constexpr std::size_t kSignatureBytes = 8;

std::uint32_t bigEndian32(const std::string& bytes, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])); };
  return byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
}

}  // namespace

std::string pngDamage(const std::string& bytes) {
  if (bytes.compare(0, kSignatureBytes, kPngSignature, kSignatureBytes) != 0) return "";
  for (std::size_t at = kSignatureBytes; at + 12 <= bytes.size();) {
    const std::uint32_t length = bigEndian32(bytes, at);
    if (length > bytes.size() - at - 12) return "truncated (chunk at byte " + std::to_string(at) + " is cut)";
    const auto* type = reinterpret_cast<const Bytef*>(bytes.data() + at + 4);
    const uLong crc = ::crc32(::crc32(0L, Z_NULL, 0), type, length + 4);
    const std::string name = bytes.substr(at + 4, 4);
    if (crc != bigEndian32(bytes, at + 8 + length))
      return "chunk " + name + " at byte " + std::to_string(at) + " fails its CRC";
    if (name == "IEND") return "";
    at += 12 + length;
  }
  return "truncated (no IEND chunk)";
}

cv::Mat readGrayImage(const std::string& path) {
  const std::string bytes = fileText(path, "image");
  const std::string damage = pngDamage(bytes);
  if (!damage.empty()) throw std::invalid_argument(path + ": damaged PNG: " + damage);
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  cv::Mat image = bytes.empty() ? cv::Mat() : cv::imdecode(encoded, cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw std::invalid_argument(path + ": not an image OpenCV can read");
  return image;
}

}  // namespace flexnav
