// The frame writer as the renderers use it: frames written as PNG on its thread, a video placed
// only by finish(), and a blank picture or a failed write reported as one error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/ui/render/frame_fixtures.h"
#include "ui/render/picture_writer.h"

namespace flexnav {
namespace {

bool startsWith(const std::string& path, const std::string& bytes) {
  std::string head(bytes.size(), '\0');
  std::ifstream(path, std::ios::binary).read(head.data(), static_cast<std::streamsize>(head.size()));
  return head == bytes;
}

TEST(PictureWriter, EveryFrameBecomesAPngAndTheVideoIsPlacedAtTheEnd) {
  Scratch scratch;
  PictureWriter writer(kBackground);
  writer.startVideo(scratch / "replay.ogv", 10);
  for (int i = 0; i < 5; ++i) writer.submit(picture(40 + 10 * i), scratch / ("frame_" + std::to_string(i) + ".png"));
  writer.finish();
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(startsWith(scratch / ("frame_" + std::to_string(i) + ".png"), "\x89PNG"));
  EXPECT_TRUE(startsWith(scratch / "replay.ogv", "OggS"));
  EXPECT_EQ(scratch.files(), 6) << "no temporary video left beside it";
}

TEST(PictureWriter, AnAviIsMotionJpeg) {
  Scratch scratch;
  PictureWriter writer(kBackground);
  writer.startVideo(scratch / "replay.avi", 10);
  for (int i = 0; i < 3; ++i) writer.submit(picture(50), scratch / ("frame_" + std::to_string(i) + ".png"));
  writer.finish();
  EXPECT_TRUE(startsWith(scratch / "replay.avi", "RIFF"));
}

TEST(PictureWriter, ABlankPictureIsAnErrorAndLeavesNoVideo) {
  Scratch scratch;
  PictureWriter writer(kBackground);
  writer.startVideo(scratch / "replay.ogv", 10);
  writer.submit(picture(50), scratch / "frame_0.png");
  writer.submit(picture(20), scratch / "frame_1.png");  // 400 lit pixels: nothing drawn to speak of
  try {
    writer.finish();
    FAIL() << "a blank picture must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), scratch / "frame_1.png" + ": the rendered picture is blank");
  }
  EXPECT_FALSE(std::filesystem::exists(scratch / "frame_1.png"));
  EXPECT_FALSE(std::filesystem::exists(scratch / "replay.ogv"));
}

TEST(PictureWriter, AFailedWriteIsThrownOnTheNextFrame) {
  Scratch scratch;
  PictureWriter writer(kBackground);
  writer.submit(picture(50), scratch / "no_such_folder/frame_0.png");
  EXPECT_THROW(
      {
        for (int i = 0; i < 10; ++i) writer.submit(picture(50), scratch / ("frame_" + std::to_string(i) + ".png"));
        writer.finish();
      },
      std::runtime_error);
}

}  // namespace
}  // namespace flexnav
