// The MP4 video as a player sees it, decoded with FFmpeg's libraries: H.264, 4:2:0, the size and
// frames it was given over frames/fps seconds, the index before the data, the picture upright;
// odd sizes cropped to even, and names and folders it cannot write refused before any frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/ui/render/decoded_video.h"
#include "tests/ui/render/frame_fixtures.h"
#include "ui/render/mp4_writer.h"
#include "ui/render/picture_writer.h"
#include "ui/render/video_writer.h"

namespace flexnav {
namespace {

// `frames` pictures through the frame writer as `flexnav render --video` writes them.
void writeVideo(const std::string& path, int frames, double fps, int width = 160, int height = 120) {
  PictureWriter writer(kBackground);
  writer.startVideo(path, fps);
  for (int i = 0; i < frames; ++i) writer.submit(picture(30 + i % 20, width, height), "");
  writer.finish();
}

uint8_t lumaAt(const DecodedVideo& video, int x, int y_from_top) { return video.first_luma[y_from_top * video.width + x]; }

TEST(Mp4Writer, ThisMachineHasTheH264Encoder) { EXPECT_TRUE(h264EncoderAvailable()); }

TEST(Mp4Writer, APlayableH264VideoOfTheFramesGiven) {
  Scratch scratch;
  writeVideo(scratch / "replay.mp4", 24, 12.0);
  const DecodedVideo video = decodeVideo(scratch / "replay.mp4");
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.pixel_format, "yuv420p");
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 120);
  EXPECT_EQ(video.frames, 24);
  EXPECT_NEAR(video.duration_s, 24 / 12.0, 1e-3);
  EXPECT_NEAR(video.fps, 12.0, 1e-6);
  EXPECT_TRUE(video.index_first) << "'moov' before 'mdat': it plays while it loads";
  EXPECT_EQ(scratch.files(), 1) << "no temporary video left beside it";
}

TEST(Mp4Writer, ThePictureIsUpright) {
  Scratch scratch;
  writeVideo(scratch / "replay.mp4", 3, 10.0);
  const DecodedVideo video = decodeVideo(scratch / "replay.mp4");
  ASSERT_EQ(video.first_luma.size(), 160u * 120u);
  // The square lies in VTK's first rows: the bottom of the picture as shown.
  EXPECT_GT(lumaAt(video, 10, 110), 180) << "bright at the bottom left";
  EXPECT_LT(lumaAt(video, 10, 10), 60) << "background at the top left";
  EXPECT_LT(lumaAt(video, 150, 110), 60) << "background at the bottom right";
}

TEST(Mp4Writer, AFrameRateOfNoWholeNumberKeepsTheDuration) {
  Scratch scratch;
  writeVideo(scratch / "replay.mp4", 15, 7.5);
  const DecodedVideo video = decodeVideo(scratch / "replay.mp4");
  EXPECT_EQ(video.frames, 15);
  EXPECT_NEAR(video.duration_s, 2.0, 1e-3);
}

TEST(Mp4Writer, AnOddSizeLosesItsLastRowAndColumn) {
  Scratch scratch;
  writeVideo(scratch / "odd.mp4", 5, 10.0, 161, 121);
  const DecodedVideo video = decodeVideo(scratch / "odd.mp4");
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 120);
  EXPECT_EQ(video.frames, 5);
  EXPECT_GT(lumaAt(video, 10, 110), 180) << "upright, the square kept";
}

TEST(Mp4Writer, AFolderThatCannotBeWrittenIsRefusedBeforeAnyFrame) {
  Scratch scratch;
  std::ofstream(scratch / "a_file") << "not a folder";
  PictureWriter writer(kBackground);
  try {
    writer.startVideo(scratch / "a_file/replay.mp4", 10);
    FAIL() << "a video in a file that is no folder must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + scratch / "a_file/replay.mp4" + ": ", 0), 0u) << e.what();
  }
  EXPECT_EQ(scratch.files(), 1) << "nothing written beside it";
}

TEST(Mp4Writer, ANameOfNoVideoKindIsRefusedWithTheAcceptedOnes) {
  try {
    videoKindOf("replay.mp5");
    FAIL() << ".mp5 is no video kind";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "replay.mp5: give a .mp4 (H.264), .ogv (Ogg Theora) or .avi (Motion JPEG) name");
  }
  EXPECT_EQ(videoKindOf("a/replay.mp4"), VideoKind::kMp4);
  EXPECT_EQ(videoKindOf("replay.ogv"), VideoKind::kOggTheora);
  EXPECT_EQ(videoKindOf("replay.avi"), VideoKind::kMotionJpeg);
}

TEST(Mp4Writer, ABlankPictureLeavesNoVideo) {
  Scratch scratch;
  {
    PictureWriter writer(kBackground);
    writer.startVideo(scratch / "replay.mp4", 10);
    writer.submit(picture(50), scratch / "frame_0.png");
    writer.submit(picture(20), scratch / "frame_1.png");  // blank: an error
    EXPECT_THROW(writer.finish(), std::runtime_error);
  }
  EXPECT_FALSE(std::filesystem::exists(scratch / "replay.mp4"));
  EXPECT_EQ(scratch.files(), 1) << "the first frame's picture alone, no temporary video";
}

}  // namespace
}  // namespace flexnav
