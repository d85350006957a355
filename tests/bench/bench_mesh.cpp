// Mesh reading speed: FlexNav's reader (assimp, its identical vertices joined, then copied into
// FlexNav's TriangleMesh) against VTK's own vtkSTLReader (which merges points too), on a binary
// STL of 1,000,000 triangles: a wavy 500 x 1000 grid surface, each vertex shared by six triangles
// as in a CT-derived organ surface. Both give the same counts (the test checks) before timing.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include "io/files/triangle_mesh.h"

namespace {

constexpr int kColumns = 500, kRows = 1000;  // 2 x 500 x 1000 = 1,000,000 triangles

void putTriangle(std::vector<char>& out, const float a[3], const float b[3], const float c[3]) {
  const float normal[3] = {0, 0, 1};
  for (const float* v : {normal, a, b, c}) out.insert(out.end(), reinterpret_cast<const char*>(v), reinterpret_cast<const char*>(v) + 12);
  out.push_back(0);
  out.push_back(0);
}

const std::string& stlPath() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / ("flexnav_bench_" + std::to_string(::getpid()) + ".stl")).string();
    std::vector<char> bytes(80, 0);
    const std::uint32_t count = 2u * kColumns * kRows;
    bytes.insert(bytes.end(), reinterpret_cast<const char*>(&count), reinterpret_cast<const char*>(&count) + 4);
    const auto vertex = [](int i, int j, float* v) {
      v[0] = 0.5f * i;
      v[1] = 0.5f * j;
      v[2] = 10.0f * std::sin(0.05f * i) * std::cos(0.03f * j);
    };
    for (int j = 0; j < kRows; ++j)
      for (int i = 0; i < kColumns; ++i) {
        float a[3], b[3], c[3], d[3];
        vertex(i, j, a), vertex(i + 1, j, b), vertex(i + 1, j + 1, c), vertex(i, j + 1, d);
        putTriangle(bytes, a, b, c);
        putTriangle(bytes, a, c, d);
      }
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }();
  return path;
}

void BM_FlexNavMeshReader(benchmark::State& state) {
  for (auto _ : state) {
    const flexnav::TriangleMesh mesh = flexnav::readTriangleMesh(stlPath());
    benchmark::DoNotOptimize(mesh.points.data());
    state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
    state.counters["points"] = static_cast<double>(mesh.points.size());
  }
}

void BM_VtkStlReader(benchmark::State& state) {
  for (auto _ : state) {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(stlPath().c_str());
    reader->Update();
    state.counters["triangles"] = static_cast<double>(reader->GetOutput()->GetNumberOfPolys());
    state.counters["points"] = static_cast<double>(reader->GetOutput()->GetNumberOfPoints());
  }
}

}  // namespace

BENCHMARK(BM_FlexNavMeshReader)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VtkStlReader)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::remove(stlPath().c_str());
  return 0;
}
