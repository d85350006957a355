#pragma once
// Camera images from files, checked before OpenCV decodes them: libpng prints its own line on
// stderr about a damaged PNG before OpenCV gives up ("libpng error: bad adaptive filter value"),
// so a PNG is first walked chunk by chunk (length, type, CRC-32) up to its IEND chunk.
#include <string>

#include <opencv2/core.hpp>

namespace flexnav {

/// Why the bytes are not a whole PNG ("chunk IDAT at byte 4711 fails its CRC", "truncated
/// (no IEND chunk)"), or "" when they are one, or are not PNG at all.
std::string pngDamage(const std::string& bytes);

/// A grayscale image; throws std::invalid_argument "PATH: reason" (no such file, damaged PNG,
/// not an image OpenCV can read).
cv::Mat readGrayImage(const std::string& path);

}  // namespace flexnav
