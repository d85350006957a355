#pragma once
// A video file as a player sees it, read with FFmpeg's libraries (there is no ffprobe on every
// machine the tests run on): its first video stream's codec, pixel format, size, duration, every
// frame decoded and counted, the luma of the first one; and for MP4 whether the index (the 'moov'
// box) comes before the data ('mdat'), so that it plays while it loads.
#include <cstdint>
#include <string>
#include <vector>

namespace flexnav {

struct DecodedVideo {
  std::string codec;         // FFmpeg's short name: "h264", "theora", "mjpeg"
  std::string pixel_format;  // "yuv420p", ...
  int width = 0, height = 0;
  int frames = 0;            // decoded
  double duration_s = 0.0;   // the stream's, else the container's
  double fps = 0.0;          // the stream's average frame rate
  bool index_first = false;  // MP4: 'moov' before 'mdat'
  std::vector<uint8_t> first_luma;  // width x height, top row first
};

/// Throws std::runtime_error for a file FFmpeg cannot open or that holds no video stream.
DecodedVideo decodeVideo(const std::string& path);

/// The order of an MP4 file's top-level boxes: whether 'moov' comes before 'mdat'.
bool mp4IndexFirst(const std::string& path);

}  // namespace flexnav
