// Render speed at 1280x720 with the 100k-triangle CT colon: FlexNav's scene (the translucent colon,
// the plan, the instrument's tube and sensor beads, legend and caption; a new shape every frame)
// against a bare VTK render of the same mesh with the same look, in one run; and a whole frame of
// `flexnav render` (the scene read back and written as PNG). Needs a display: run it under
// `xvfb-run -a` (llvmpipe), as `flexnav render` does. The PNG is written on the frame writer's
// thread while the next frame renders, as in `flexnav render`.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "io/files/path_json.h"
#include "tests/bench/bench_scene.h"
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

void BM_BareVtkMesh(benchmark::State& state) {
  vtkNew<vtkFlexNavMeshReader> reader;  // the same points, triangles and normals as the scene's
  reader->SetFileName(kColon.c_str());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.93, 0.62, 0.55);
  actor->GetProperty()->SetOpacity(0.22);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);  // as the scene: no multisampling
  window->SetSize(kWidth, kHeight);
  window->AddRenderer(renderer);
  coronalView(renderer);
  for (auto _ : state) window->Render();
  state.SetItemsProcessed(state.iterations());  // items/s = frames per second
}

void BM_FlexNavScene(benchmark::State& state) {
  const flexnav::Polyline plan = flexnav::readPlannedPath(kColonPlan);
  flexnav::SceneRenderer scene(flexnav::SceneSettings{{kColon}, plan, kWidth, kHeight, 6.5, flexnav::CameraMode::kFixed, {}});
  double advanced_mm = 0.0;
  for (auto _ : state) scene.draw(lyingAlong(plan, advanced_mm += 10.0));
  state.SetItemsProcessed(state.iterations());
}

void BM_FlexNavFrameToPng(benchmark::State& state) {
  const flexnav::Polyline plan = flexnav::readPlannedPath(kColonPlan);
  flexnav::SceneRenderer scene(flexnav::SceneSettings{{kColon}, plan, kWidth, kHeight, 6.5, flexnav::CameraMode::kFixed, {}});
  const std::string png = (std::filesystem::temp_directory_path() / ("flexnav_bench_" + std::to_string(::getpid()) + ".png")).string();
  double advanced_mm = 0.0;
  for (auto _ : state) scene.render(lyingAlong(plan, advanced_mm += 10.0), png);
  scene.finish();
  state.SetItemsProcessed(state.iterations());
  std::remove(png.c_str());
}

}  // namespace

BENCHMARK(BM_BareVtkMesh)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_FlexNavScene)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_FlexNavFrameToPng)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

BENCHMARK_MAIN();
