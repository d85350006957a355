// flexnav demo: the main job on the embedded default. Simulates the demo colonoscope entering
// the CT-derived colon, streams it through the live path with its tracked base (ui/demo_device_run.h),
// replays the recording and renders it inside the translucent colon (97k triangles) and the body
// outline, with the colon midline as the plan, off-screen, to PNGs; report.json holds the figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/common/percentile.h"
#include "core/common/units.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/loop_detection.h"
#include "core/shape/shape_error.h"
#include "core/sim/simulated_calibration.h"
#include "io/files/calibration_json.h"
#include "io/files/atomic_file.h"
#include "io/files/path_json.h"
#include "io/files/shape_csv.h"
#include "io/files/simulation_files.h"
#include "io/files/text_format.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/recording_shapes.h"
#include "ui/commands.h"
#include "ui/demo_device_run.h"
#include "ui/display_check.h"
#include "ui/progress.h"
#include "ui/resource_paths.h"
#include "ui/scene_renderer.h"
#include "ui/simulation_setup.h"

namespace flexnav {

namespace {

struct DemoOptions {
  std::string out = "out/demo";
  double speed = 1.0;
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

// The chain calibrated the way `flexnav calibrate --chain` does, from a simulated calibration
// session of the same sensors (same seed); none without sensor errors.
std::string writeCalibration(const PreparedSimulation& sim, const SimulationOptions& options, const std::filesystem::path& out) {
  if (options.noise == "none") return "";
  const std::string path = (out / "calibration.json").string();
  const auto reports = simulatedTumbleReports(sim.instrument, sim.settings);
  writeFileAtomically(path, chainCalibrationJson(reports, "a simulated calibration session", kStandardGravity_mps2).dump(2) + "\n");
  std::cout << "calibration: " << path << " (" << reports.size() << " sensors, from a 60 s simulated calibration session)\n";
  return path;
}

nlohmann::json errorJson(const ShapeError& e) {
  return {{"rms_mm", e.rms_mm}, {"tip_rms_mm", e.tip_rms_mm}, {"max_mm", e.max_mm}, {"tip_max_mm", e.tip_max_mm}, {"times", e.frames}};
}

// The replay: the recording's shapes with the look-ahead, as `flexnav shape` makes them.
RecordingShapes replayShapes(const std::string& recording, double every_s) {
  RecordingShapeOptions options;
  options.settings.every_s = every_s;
  options.settings.look_ahead_s = kReplayLookAhead_s;
  return shapesOfRecording(recording, options);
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

  const std::string calibration = writeCalibration(sim, sim_options, out);
  ChainShapeSetup setup = readChainShapeSetup((out / "sim" / "instrument.json").string(), calibration);
  const std::string recording = (out / "procedure.fnrec").string();
  std::cout << formatted("device: streaming the procedure at %gx real time (virtual microcontroller on a pty, base from the "
                         "simulated tracker over OpenIGTLink)\n", demo.speed);
  const DeviceRunResult run = runThroughDevice(result, sim.settings, std::move(setup), demo.speed, recording);
  const DecoderStats& got = run.received.stats;
  std::cout << formatted("device: %llu frames sent, %llu received, %llu lost, %llu CRC errors, %llu base poses; live latency "
                         "p50 %.2f ms, p99 %.2f ms; recorded to %s\n",
                         static_cast<unsigned long long>(run.sent.frames_sent), static_cast<unsigned long long>(got.frames),
                         static_cast<unsigned long long>(got.dropped_frames), static_cast<unsigned long long>(got.crc_errors),
                         static_cast<unsigned long long>(run.received.base_poses), percentile(run.latencies_ms, 0.5),
                         percentile(run.latencies_ms, 0.99), recording.c_str());
  const ShapeError live = compareWithTruth(run.live, result.centrelines);
  std::cout << formatted("live: %.1f mm rms from the truth, tip %.1f mm rms, max %.1f mm (%d times)\n", live.rms_mm,
                         live.tip_rms_mm, live.max_mm, live.frames);
  const RecordingShapes replay = replayShapes(recording, sim.settings.centreline_every_s);
  const std::vector<TimedShape>& shapes = replay.shapes;
  const ShapeError error = compareWithTruth(shapes, result.centrelines);
  writeShapeCsv((out / "shape.csv").string(), shapes);
  std::cout << formatted("shape: %s (%zu shapes replayed from the recording, %g s look-ahead), %.1f mm rms from the truth, "
                         "tip %.1f mm rms\n", (out / "shape.csv").string().c_str(), shapes.size(), kReplayLookAhead_s,
                         error.rms_mm, error.tip_rms_mm);
  nlohmann::json report = {
      {"calibration", calibration},
      {"device", {{"frames_sent", run.sent.frames_sent}, {"frames_received", got.frames}, {"frames_lost", got.dropped_frames},
                  {"crc_errors", got.crc_errors}, {"base_poses", run.received.base_poses}, {"speed", demo.speed},
                  {"latency_p50_ms", percentile(run.latencies_ms, 0.5)}, {"latency_p99_ms", percentile(run.latencies_ms, 0.99)}}},
      {"shape_live", errorJson(live)}, {"shape_replay", errorJson(error)},
      {"files", {{"recording", recording}, {"shapes", (out / "shape.csv").string()}, {"simulation", (out / "sim").string()}}}};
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
    report["files"]["pictures"].push_back(png);
  }
  renderer.finish();
  writeFileAtomically((out / "report.json").string(), report.dump(2) + "\n");
  std::cout << "report: " << (out / "report.json").string() << "\n";
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto sim_options = std::make_shared<SimulationOptions>();
  auto demo = std::make_shared<DemoOptions>();
  CLI::App* c = app.add_subcommand(
      "demo", "The main job on the embedded default: simulate the demo colonoscope (1.6 m, 32 IMUs)\n"
      "entering the CT-derived colon, calibrate its sensors from a simulated calibration session,\n"
      "stream the procedure through the live path (the virtual microcontroller on a pseudo-terminal,\n"
      "the handle's pose from the simulated optical tracker over OpenIGTLink, recorded together),\n"
      "judge the live shape and the replayed one against the truth, and render the replay (the true\n"
      "shape as a white line) inside the translucent colon to PNGs; writes the simulation, the\n"
      "recording, calibration.json, shape.csv, report.json and the pictures");
  addSimulationOptions(*c, *sim_options);
  c->add_option("--out", demo->out, "output folder")->capture_default_str();
  c->add_option("--speed", demo->speed, "the procedure streams through the device this many times faster than real time")
      ->check(CLI::Range(0.1, 50.0))->capture_default_str();
  c->add_option("--frames", demo->frames, "pictures to render, evenly over the procedure")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  c->add_option("--width", demo->width, "picture width (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->add_option("--height", demo->height, "picture height (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->callback([sim_options, demo] { runDemo(*sim_options, *demo); });
}

}  // namespace flexnav
