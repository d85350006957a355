// flexnav demo: the main job on the embedded default. Simulates the demo colonoscope entering
// the CT-derived colon and renders it inside the translucent colon (97k triangles) and the body
// outline, with the colon midline as the plan, off-screen, to PNGs.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/common/units.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/loop_detection.h"
#include "core/shape/shape_error.h"
#include "core/sim/simulated_calibration.h"
#include "io/files/atomic_file.h"
#include "io/files/path_json.h"
#include "io/files/shape_csv.h"
#include "io/files/simulation_files.h"
#include "io/files/text_format.h"
#include "ui/commands.h"
#include "ui/display_check.h"
#include "ui/progress.h"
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

// The reconstructed shape as the tube with its sensors, the truth as a thin line beside it.
SceneFrame shapeFrame(const TimedShape& shape, const TruthCentreline& truth) {
  const ShapeError error = compareWithTruth({shape}, {truth});
  SceneFrame frame;
  for (const auto& p : shape.shape.centreline) frame.centreline_mm.push_back(p.position_mm);
  frame.sensors_mm = shape.shape.sensor_positions_mm;
  for (const auto& p : truth.points) frame.reference_mm.push_back(p.position_mm);
  const size_t loops = detectLoops(shape.shape.centreline).size();
  frame.caption = formatted("FlexNav  t = %5.1f s   shape from %zu IMUs   white: truth (%.1f mm rms)%s", shape.t_s,
                            frame.sensors_mm.size(), error.rms_mm, loops ? "   LOOP" : "");
  return frame;
}

std::vector<TimedShape> reconstruct(const PreparedSimulation& sim, const SimulationResult& result,
                                    const SimulationOptions& options) {
  ShapePipelineSettings settings;
  settings.every_s = sim.settings.centreline_every_s;
  settings.look_ahead_s = kReplayLookAhead_s;  // a replay of the recorded procedure, as `flexnav shape` makes it
  auto samples = bySensor(result.imu);
  if (options.noise != "none") samples = applyCalibration(calibrateFromSimulatedTumble(sim.instrument, sim.settings), std::move(samples));
  return reconstructShapes(sim.instrument, samples, PoseTrack(result.base_poses), settings, terminalProgress("shape"));
}

const TimedShape* shapeAt(const std::vector<TimedShape>& shapes, double t_s) {
  for (const TimedShape& s : shapes)
    if (std::abs(s.t_s - t_s) < 1e-6) return &s;
  return nullptr;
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
  // The demo draws the colon mesh, which the path would leave.
  if (!std::isnan(sim_options.entry_pitch_deg))
    throw std::invalid_argument("--entry-pitch-deg turns the path but not the colon it draws: use it with simulate");
  ensureDisplay();
  const PreparedSimulation sim = prepareSimulation(sim_options);
  prepareOutputFolder(demo.out);
  std::cout << sim.description << "\n";
  const SimulationResult result = runWithProgress(sim);
  const std::filesystem::path out = demo.out;
  writeSimulation((out / "sim").string(), result, sim.instrument, sim.settings);
  std::cout << "simulation: " << (out / "sim").string() << " (" << result.sample_times
            << " samples x " << sim.instrument.sensors.size() << " sensors)\n";

  const std::vector<TimedShape> shapes = reconstruct(sim, result, sim_options);
  const ShapeError error = compareWithTruth(shapes, result.centrelines);
  writeShapeCsv((out / "shape.csv").string(), shapes);
  std::cout << formatted("shape: %s (%zu shapes, %g s look-ahead), %.1f mm rms from the truth, tip %.1f mm rms\n",
                         (out / "shape.csv").string().c_str(), shapes.size(), kReplayLookAhead_s, error.rms_mm,
                         error.tip_rms_mm);

  const std::string anatomy = "anatomy/EdinGCA_3D_00090/";
  SceneRenderer renderer(SceneSettings{{resourcePath(anatomy + "large_intestine_100k.stl")},
                                       readPlannedPath(resourcePath(anatomy + "large_intestine_path.json")), demo.width,
                                       demo.height, 0.5 * sim.instrument.diameter_mm, CameraMode::kFixed,
                                       {resourcePath(anatomy + "body.stl")}});
  int index = 0;
  for (size_t pick : evenlySpread(result.centrelines.size(), demo.frames)) {
    const TruthCentreline& truth = result.centrelines[pick];
    const TimedShape* shape = shapeAt(shapes, truth.t_s);
    if (!shape) continue;  // still in the cradle: no shape yet
    const std::string png = (out / formatted("frame_%03d.png", index++)).string();
    renderer.render(shapeFrame(*shape, truth), png);
    std::cout << "picture: " << png << "\n";
  }
  renderer.finish();
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto sim_options = std::make_shared<SimulationOptions>();
  auto demo = std::make_shared<DemoOptions>();
  CLI::App* c = app.add_subcommand(
      "demo", "The main job on the embedded default: simulate the demo colonoscope (1.6 m, 32 IMUs)\n"
      "entering the CT-derived colon, calibrate its sensors from a simulated calibration recording,\n"
      "reconstruct its shape from the IMUs and render it (with the true shape as a white line) inside\n"
      "the translucent colon to PNGs; writes the simulation, shape.csv and the pictures");
  addSimulationOptions(*c, *sim_options);
  c->add_option("--out", demo->out, "output folder")->capture_default_str();
  c->add_option("--frames", demo->frames, "pictures to render, evenly over the procedure")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  c->add_option("--width", demo->width, "picture width (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->add_option("--height", demo->height, "picture height (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->callback([sim_options, demo] { runDemo(*sim_options, *demo); });
}

}  // namespace flexnav
