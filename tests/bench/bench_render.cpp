// Render speed at 1280x720 with the 100k-triangle CT colon: FlexNav's scene (the translucent colon,
// the plan, the instrument's tube and sensor beads, legends and caption; a new shape every frame)
// against a bare VTK render of the same mesh with the same look in the same window, in one run; the
// scene read back as `flexnav render` reads it against the bare render read back the same way; and a
// whole frame of `flexnav render` (read back and written as PNG, on the frame writer's thread while
// the next frame renders); and the scene and the bare render frame by frame in turn, whose ratio
// (medians, wall and CPU time of every thread) holds while other work loads the machine. After the
// table: each FlexNav figure as a share of its bare VTK baseline's speed (1.0x: as fast) and where
// the scene's frame time goes (SceneRenderer's own FrameTimes; on llvmpipe a layer's time is mostly
// the setting up of its drawing, and the rasterising threads are waited for where the frame first
// writes what they still read: the caption's texture in the 2D layer, and the frame's end in "the
// rest", as for the bare render). The bare render keeps VTK's defaults, its translucent surfaces
// blended order-independently; the scene blends them in drawing order (scene_renderer.cpp: the
// same picture to the eye, for less). Needs a display: run it under `xvfb-run -a` (llvmpipe), as
// `flexnav render` does.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include "core/geometry/polyline.h"
#include "io/files/path_json.h"
#include "tests/bench/bench_scene.h"
#include "ui/render/frame_times.h"
#include "ui/render/scene_renderer.h"
#include "vtkFlexNavMeshReader.h"

namespace {

constexpr int kWidth = 1280, kHeight = 720;
using flexnav::bench::kColon;
using flexnav::bench::kColonPlan;
using flexnav::bench::lyingAlong;

// The view FlexNav's fixed camera takes of this colon: along y (its thinnest extent), z up, zoomed.
void coronalView(vtkRenderer* renderer) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -1, 0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Zoom(1.25);
}

// The colon alone with the scene's look, in a window set up as the scene's, read back as the scene's.
struct BareColon {
  vtkNew<vtkFlexNavMeshReader> reader;  // the same points, triangles and normals as the scene's
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkWindowToImageFilter> grab;
  flexnav::RendererTimer layer3d{renderer};

  BareColon() {
    reader->SetFileName(kColon.c_str());
    mapper->SetInputConnection(reader->GetOutputPort());
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.93, 0.62, 0.55);
    actor->GetProperty()->SetOpacity(0.22);
    renderer->AddActor(actor);
    renderer->SetUseDepthPeeling(0);
    window->SetOffScreenRendering(1);
    window->SetAlphaBitPlanes(1);
    window->SetMultiSamples(0);
    window->SetSize(kWidth, kHeight);
    window->AddRenderer(renderer);
    coronalView(renderer);
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
  }
  vtkSmartPointer<vtkImageData> readBack() {
    grab->Modified();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
  }
};

// The scene's FrameTimes summed over a benchmark's frames, reported as means (ms a frame).
struct FrameTimeSums {
  flexnav::FrameTimes sum;
  void add(const flexnav::FrameTimes& t) {
    sum.geometry_ms += t.geometry_ms, sum.legends_ms += t.legends_ms, sum.scene_ms += t.scene_ms, sum.annotations_ms += t.annotations_ms;
    sum.render_ms += t.render_ms, sum.capture_ms += t.capture_ms;
  }
  void report(benchmark::State& state) const {
    const auto mean = [](double total) { return benchmark::Counter(total, benchmark::Counter::kAvgIterations); };
    state.counters["geometry_ms"] = mean(sum.geometry_ms);
    state.counters["legends_ms"] = mean(sum.legends_ms);
    state.counters["layer3d_ms"] = mean(sum.scene_ms);
    state.counters["layer2d_ms"] = mean(sum.annotations_ms);
    state.counters["render_ms"] = mean(sum.render_ms);
    state.counters["capture_ms"] = mean(sum.capture_ms);
  }
};

void BM_BareVtkMesh(benchmark::State& state) {
  BareColon bare;
  double layer3d_ms = 0.0;
  for (auto _ : state) {
    bare.window->Render();
    layer3d_ms += bare.layer3d.lastMs();
  }
  state.counters["layer3d_ms"] = benchmark::Counter(layer3d_ms, benchmark::Counter::kAvgIterations);
  state.SetItemsProcessed(state.iterations());  // items/s = frames per second
}

void BM_BareVtkMeshReadBack(benchmark::State& state) {
  BareColon bare;
  double capture_ms = 0.0;
  for (auto _ : state) {
    bare.window->Render();
    const flexnav::Stopwatch capture;
    benchmark::DoNotOptimize(bare.readBack().Get());
    capture_ms += capture.ms();
  }
  state.counters["capture_ms"] = benchmark::Counter(capture_ms, benchmark::Counter::kAvgIterations);
  state.SetItemsProcessed(state.iterations());
}

// Frames of the scene, a new shape each, made by `frame` (draw(), or render() with or without a
// PNG), the means of their FrameTimes as counters.
template <typename Frame>
void sceneFrames(benchmark::State& state, Frame frame) {
  const flexnav::Polyline plan = flexnav::readPlannedPath(kColonPlan);
  flexnav::SceneRenderer scene(flexnav::SceneSettings{{kColon}, plan, kWidth, kHeight, 6.5, flexnav::CameraMode::kFixed, {}});
  double advanced_mm = 0.0;
  FrameTimeSums times;
  for (auto _ : state) {
    frame(scene, lyingAlong(plan, advanced_mm += 10.0));
    times.add(scene.lastFrameTimes());
  }
  scene.finish();
  times.report(state);
  state.SetItemsProcessed(state.iterations());
}

void BM_FlexNavScene(benchmark::State& state) {
  sceneFrames(state, [](flexnav::SceneRenderer& scene, const flexnav::SceneInstant& instant) { scene.draw(instant); });
}

// render() with no PNG and no video: the frame read back and handed to the writer, which drops it.
void BM_FlexNavSceneReadBack(benchmark::State& state) {
  sceneFrames(state, [](flexnav::SceneRenderer& scene, const flexnav::SceneInstant& instant) { scene.render(instant, ""); });
}

void BM_FlexNavFrameToPng(benchmark::State& state) {
  const std::string png = (std::filesystem::temp_directory_path() / ("flexnav_bench_" + std::to_string(::getpid()) + ".png")).string();
  sceneFrames(state, [&png](flexnav::SceneRenderer& scene, const flexnav::SceneInstant& instant) { scene.render(instant, png); });
  std::remove(png.c_str());
}

// The process's CPU time (every thread: the renderer's rasterising threads too), in ms.
double processCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

// Wall and CPU time (every thread) of each frame; their medians, which a burst of other work on
// the machine moves less than it moves means.
struct FrameCost {
  std::vector<double> wall_ms, cpu_ms;
  template <typename Frame>
  void add(Frame frame) {
    const flexnav::Stopwatch wall;
    const double cpu = processCpuMs();
    frame();
    cpu_ms.push_back(processCpuMs() - cpu);
    wall_ms.push_back(wall.ms());
  }
  void report(benchmark::State& state, const std::string& name) const {
    state.counters[name + "_ms"] = median(wall_ms);
    state.counters[name + "_cpu_ms"] = median(cpu_ms);
  }
};

// A bare frame and a scene frame in turn, each timed (medians): other work loading the machine
// slows both alike, so their ratio holds where the separate runs' does not; and their CPU time
// (every thread), which the load changes less than wall time.
void BM_SceneAndBareInTurn(benchmark::State& state) {
  BareColon bare;
  const flexnav::Polyline plan = flexnav::readPlannedPath(kColonPlan);
  flexnav::SceneRenderer scene(flexnav::SceneSettings{{kColon}, plan, kWidth, kHeight, 6.5, flexnav::CameraMode::kFixed, {}});
  double advanced_mm = 0.0;
  FrameCost bare_frames, scene_frames;
  for (auto _ : state) {
    bare_frames.add([&bare] { bare.window->Render(); });
    const flexnav::SceneInstant instant = lyingAlong(plan, advanced_mm += 10.0);
    scene_frames.add([&] { scene.draw(instant); });
  }
  bare_frames.report(state, "bare");
  scene_frames.report(state, "scene");
}

// The console's table, each benchmark's last run kept for the summary.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) runs_[run.run_name.function_name] = run;
  }
  bool has(const std::string& name) const { return runs_.count(name) > 0; }
  double ms(const std::string& name) const { return runs_.at(name).GetAdjustedRealTime(); }
  double counter(const std::string& name, const std::string& counter) const { return runs_.at(name).counters.at(counter).value; }

 private:
  std::map<std::string, Run> runs_;
};

void printRatio(const SummaryReporter& runs, const char* what, const std::string& flexnav, const std::string& bare) {
  if (!runs.has(flexnav) || !runs.has(bare)) return;
  std::printf("%s: %.1f ms a frame against bare VTK's %.1f: %.2fx as fast\n", what, runs.ms(flexnav), runs.ms(bare),
              runs.ms(bare) / runs.ms(flexnav));
}

void printBreakdown(const SummaryReporter& runs, const std::string& name) {
  if (!runs.has(name)) return;
  const auto at = [&](const char* counter) { return runs.counter(name, counter); };
  std::printf("  %s, ms a frame: geometry %.2f | legends drawn anew %.2f | Render() %.2f = 3D layer %.2f + legends and caption %.2f"
              " + the rest %.2f | read back %.2f | outside draw() and render() %.2f\n",
              name.c_str(), at("geometry_ms"), at("legends_ms"), at("render_ms"), at("layer3d_ms"), at("layer2d_ms"),
              at("render_ms") - at("layer3d_ms") - at("layer2d_ms"), at("capture_ms"),
              runs.ms(name) - at("geometry_ms") - at("legends_ms") - at("render_ms") - at("capture_ms"));
}

}  // namespace

BENCHMARK(BM_BareVtkMesh)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_FlexNavScene)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_BareVtkMeshReadBack)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_FlexNavSceneReadBack)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_FlexNavFrameToPng)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_SceneAndBareInTurn)->Unit(benchmark::kMillisecond)->MinTime(6.0)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  SummaryReporter runs;
  benchmark::RunSpecifiedBenchmarks(&runs);
  benchmark::Shutdown();
  printRatio(runs, "FlexNav scene", "BM_FlexNavScene", "BM_BareVtkMesh");
  printBreakdown(runs, "BM_FlexNavScene");
  printRatio(runs, "FlexNav scene read back", "BM_FlexNavSceneReadBack", "BM_BareVtkMeshReadBack");
  printBreakdown(runs, "BM_FlexNavSceneReadBack");
  if (runs.has("BM_BareVtkMesh"))
    std::printf("  BM_BareVtkMesh, ms a frame: Render() %.2f = its one layer %.2f + the rest %.2f\n", runs.ms("BM_BareVtkMesh"),
                runs.counter("BM_BareVtkMesh", "layer3d_ms"), runs.ms("BM_BareVtkMesh") - runs.counter("BM_BareVtkMesh", "layer3d_ms"));
  if (runs.has("BM_BareVtkMeshReadBack"))
    std::printf("  BM_BareVtkMeshReadBack, ms a frame: read back %.2f\n", runs.counter("BM_BareVtkMeshReadBack", "capture_ms"));
  if (runs.has("BM_SceneAndBareInTurn")) {
    const double scene_ms = runs.counter("BM_SceneAndBareInTurn", "scene_ms"), bare_ms = runs.counter("BM_SceneAndBareInTurn", "bare_ms");
    std::printf("FlexNav scene, frames in turn with bare VTK's (medians): %.1f ms a frame against %.1f: %.2fx as fast\n", scene_ms, bare_ms,
                bare_ms / scene_ms);
    const double scene_cpu = runs.counter("BM_SceneAndBareInTurn", "scene_cpu_ms"), bare_cpu = runs.counter("BM_SceneAndBareInTurn", "bare_cpu_ms");
    std::printf("  CPU time a frame (every thread): %.1f ms against %.1f: %.2fx\n", scene_cpu, bare_cpu, bare_cpu / scene_cpu);
  }
  return 0;
}
