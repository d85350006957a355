// The replay video's encoders on the demo's pictures: the same 120 rendered frames (1280x960, the
// CT colon, the plan, the instrument advancing 10 mm a frame) encoded to .avi (Motion JPEG through
// VTK's vtkFFMPEGWriter) and to .mp4 (H.264 by libx264, ui/render/mp4_writer.h), in turns, in one
// run; prints each round, each one's fastest time and size, and the ratio mp4/avi of the fastest
// and of the median round (the target: at most 1.2; exits 1 above it). Needs a display for the rendering: run it under `xvfb-run -a`.
// Usage: flexnav_bench_video [FRAMES=120] [ROUNDS=5]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include "io/files/path_json.h"
#include "tests/bench/bench_scene.h"
#include "ui/render/scene_renderer.h"
#include "ui/render/video_writer.h"

namespace {

using namespace flexnav;

constexpr int kWidth = 1280, kHeight = 960;  // the demo's
constexpr double kFps = 8.0;                 // the demo's

vtkSmartPointer<vtkImageData> readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}

// The scene's frames as `flexnav render` captures them (written as PNG, read back).
std::vector<vtkSmartPointer<vtkImageData>> renderedFrames(int count, const std::filesystem::path& scratch) {
  const Polyline plan = readPlannedPath(bench::kColonPlan);
  SceneRenderer scene(SceneSettings{{bench::kColon}, plan, kWidth, kHeight, 6.5, CameraMode::kFixed, {}});
  std::vector<std::string> pngs;
  for (int i = 0; i < count; ++i) {
    pngs.push_back((scratch / ("frame_" + std::to_string(i) + ".png")).string());
    scene.render(bench::lyingAlong(plan, 10.0 * (i + 1)), pngs.back());
  }
  scene.finish();
  std::vector<vtkSmartPointer<vtkImageData>> frames;
  for (const std::string& png : pngs) frames.push_back(readPng(png));
  return frames;
}

// Seconds to encode every frame into a new file of this kind, closed.
double encodeSeconds(VideoKind kind, const std::vector<vtkSmartPointer<vtkImageData>>& frames, const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  VideoWriter video(kind, path, kFps);
  for (const auto& frame : frames) video.add(frame);
  video.close();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 120, rounds = argc > 2 ? std::atoi(argv[2]) : 5;
  if (count < 1 || rounds < 1) {
    std::fprintf(stderr, "usage: flexnav_bench_video [FRAMES=120] [ROUNDS=5]\n");
    return 2;
  }
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / ("flexnav_bench_video_" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  const auto frames = renderedFrames(count, scratch);
  const std::string avi = (scratch / "replay.avi").string(), mp4 = (scratch / "replay.mp4").string();
  std::vector<double> avi_s, mp4_s, ratios;
  for (int round = 0; round < rounds; ++round) {  // in turns: a change of the machine's load meets both
    avi_s.push_back(encodeSeconds(VideoKind::kMotionJpeg, frames, avi));
    mp4_s.push_back(encodeSeconds(VideoKind::kMp4, frames, mp4));
    ratios.push_back(mp4_s.back() / avi_s.back());
    std::printf("round %d: .avi %.2f s, .mp4 %.2f s, ratio %.2f\n", round + 1, avi_s.back(), mp4_s.back(), ratios.back());
  }
  const double avi_best = *std::min_element(avi_s.begin(), avi_s.end()), mp4_best = *std::min_element(mp4_s.begin(), mp4_s.end());
  std::printf("%d frames %dx%d at %g fps, the fastest of %d rounds:\n", count, kWidth, kHeight, kFps, rounds);
  std::printf(".avi (Motion JPEG):  %6.2f s  %5.1f ms/frame  %6.1f MB\n", avi_best, 1e3 * avi_best / count,
              std::filesystem::file_size(avi) / 1e6);
  std::printf(".mp4 (H.264 x264):   %6.2f s  %5.1f ms/frame  %6.1f MB\n", mp4_best, 1e3 * mp4_best / count,
              std::filesystem::file_size(mp4) / 1e6);
  std::nth_element(ratios.begin(), ratios.begin() + rounds / 2, ratios.end());
  const double median = ratios[rounds / 2];
  std::printf("mp4 / avi: %.2f the fastest, %.2f the median round (target: at most 1.2)\n", mp4_best / avi_best, median);
  std::filesystem::remove_all(scratch);
  return median <= 1.2 ? 0 : 1;
}
