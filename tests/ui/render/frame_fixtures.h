#pragma once
// Frames for the writer tests: a picture of background with a bright square in VTK's first rows
// (the bottom of the picture as shown), and a scratch folder removed at the end.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace flexnav {

constexpr double kBackground[3] = {0.1, 0.1, 0.1};

// A width x height RGB picture of background with a bright square of `square` pixels a side.
inline vtkSmartPointer<vtkImageData> picture(int square, int width = 160, int height = 120) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixel = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x, pixel += 3) {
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
  int files() const {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) count += entry.is_regular_file();
    return count;
  }
};

}  // namespace flexnav
