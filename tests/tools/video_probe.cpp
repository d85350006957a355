// A video as a player sees it, for the command-line tests (there is no ffprobe on every machine
// they run on): prints JSON {codec, pixel_format, width, height, frames, duration_s, fps, index_first}.
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "tests/ui/render/decoded_video.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: video_probe VIDEO\n";
    return 2;
  }
  try {
    const flexnav::DecodedVideo v = flexnav::decodeVideo(argv[1]);
    std::cout << nlohmann::json{{"codec", v.codec}, {"pixel_format", v.pixel_format}, {"width", v.width}, {"height", v.height},
                                {"frames", v.frames}, {"duration_s", v.duration_s}, {"fps", v.fps}, {"index_first", v.index_first}}
              << "\n";
  } catch (const std::runtime_error& e) {
    std::cerr << "video_probe: " << e.what() << "\n";
    return 1;
  }
}
