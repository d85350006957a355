// The frame writer as the renderers use it: frames written as PNG on its thread, a video placed
// only by finish(), and a blank picture or a failed write reported as one error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "ui/render/picture_writer.h"

namespace flexnav {
namespace {

constexpr double kBackground[3] = {0.1, 0.1, 0.1};

// A 160x120 picture of background with a bright square of `square` pixels a side.
vtkSmartPointer<vtkImageData> picture(int square) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(160, 120, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixel = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x, pixel += 3) {
      const bool lit = x < square && y < square;
      pixel[0] = pixel[1] = pixel[2] = lit ? 230 : static_cast<unsigned char>(255 * 0.1 + 0.5);
    }
  return image;
}

struct Scratch {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("flexnav_frames_" + std::to_string(::getpid()));
  Scratch() { std::filesystem::create_directories(dir); }
  ~Scratch() { std::filesystem::remove_all(dir); }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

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
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scratch.dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 6) << "no temporary video left beside it";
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
