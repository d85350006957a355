// flexnav demo: the main job on the embedded default. Simulates the demo colonoscope entering
// the CT-derived colon and renders it inside the translucent colon, off-screen, to PNGs.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "io/atomic_file.h"
#include "io/simulation_files.h"
#include "ui/commands.h"
#include "ui/display_check.h"
#include "ui/resource_paths.h"
#include "ui/scene_renderer.h"
#include "ui/simulation_setup.h"

namespace flexnav {

namespace {

struct DemoOptions {
  std::string out = "out/demo";
  int frames = 6;
  int width = 1280;
  int height = 960;
};

SceneFrame truthFrame(const SimulationResult& result, const TruthCentreline& centreline,
                      const PreparedSimulation& sim) {
  SceneFrame frame;
  for (const auto& p : centreline.points) frame.centreline_mm.push_back(p.position_mm);
  const size_t sensors = sim.instrument.sensors.size();
  const size_t first = static_cast<size_t>(std::lround(centreline.t_s * sim.settings.rate_hz)) * sensors;
  for (size_t i = first; i < first + sensors && i < result.poses.size(); ++i)
    frame.sensors_mm.push_back(result.poses[i].sensor_to_world.position_mm);
  char caption[160];
  std::snprintf(caption, sizeof caption, "FlexNav demo   t = %5.1f s   simulated truth, %zu sensors",
                centreline.t_s, frame.sensors_mm.size());
  frame.caption = caption;
  return frame;
}

// Indices of `count` centrelines spread evenly over the procedure, the last one included.
std::vector<size_t> evenlySpread(size_t available, int count) {
  std::vector<size_t> picks;
  for (int k = 1; k <= count; ++k)
    picks.push_back(std::min(available - 1, static_cast<size_t>(std::lround(
                                                 static_cast<double>(k) * (available - 1) / count))));
  return picks;
}

void runDemo(const SimulationOptions& sim_options, const DemoOptions& demo) {
  ensureDisplay();
  const PreparedSimulation sim = prepareSimulation(sim_options);
  prepareOutputFolder(demo.out);
  std::cout << sim.description << "\n";
  const SimulationResult result = runWithProgress(sim);
  const std::filesystem::path out = demo.out;
  writeSimulation((out / "sim").string(), result, sim.instrument, sim.settings);
  std::cout << "simulation: " << (out / "sim").string() << " (" << result.sample_times
            << " samples x " << sim.instrument.sensors.size() << " sensors)\n";

  SceneRenderer renderer(resourcePath("anatomy/EdinGCA_3D_00090/large_intestine_20k.stl"),
                         demo.width, demo.height, 0.5 * sim.instrument.diameter_mm);
  int index = 0;
  for (size_t pick : evenlySpread(result.centrelines.size(), demo.frames)) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%03d.png", index++);
    const std::string png = (out / name).string();
    const long lit = renderer.render(truthFrame(result, result.centrelines[pick], sim), png);
    if (lit < 1000) throw std::runtime_error(png + ": the rendered picture is blank");
    std::cout << "picture: " << png << "\n";
  }
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto sim_options = std::make_shared<SimulationOptions>();
  auto demo = std::make_shared<DemoOptions>();
  CLI::App* c = app.add_subcommand(
      "demo", "The main job on the embedded default: simulate the demo colonoscope (1.6 m, 32 IMUs)\n"
      "entering the CT-derived colon and render it inside the translucent colon to PNGs");
  addSimulationOptions(*c, *sim_options);
  c->add_option("--out", demo->out, "output folder")->capture_default_str();
  c->add_option("--frames", demo->frames, "pictures to render, evenly over the procedure")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  c->add_option("--width", demo->width, "picture width (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->add_option("--height", demo->height, "picture height (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->callback([sim_options, demo] { runDemo(*sim_options, *demo); });
}

}  // namespace flexnav
