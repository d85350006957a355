// The demo: the main job on the embedded default, the whole system end to end. A simulated
// calibration session streamed through the device, recorded and calibrated (ui/demo/demo_calibration_step.h);
// the registration of cradle and patient in the stereo camera's frame (ui/demo/demo_registration_step.h);
// the procedure streamed through the live path with its tracked base (io/sim/procedure_through_device.h);
// the live and replayed shapes judged against the truth; the replay rendered inside the
// translucent colon (97k triangles, moved where the simulated loop pushes it) and the body outline
// with the colon midline as the plan, to key frames and a video; report.json and summary.txt hold
// the figures. Every figure is computed in core or io; this file runs the steps and prints.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>

#include "core/calibration/sensor_calibration.h"
#include "core/common/key_frames.h"
#include "core/shape/forming_loop.h"
#include "core/shape/forming_loop_events.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/shape_loops.h"
#include "core/shape/shape_error.h"
#include "core/shape/tip_on_plan.h"
#include "core/shape/transformed_shapes.h"
#include "core/sim/loop_forming_insertion.h"
#include "core/sim/moving_lumen.h"
#include "io/files/atomic_file.h"
#include "io/files/calibration_json.h"
#include "io/files/path_json.h"
#include "io/files/shape_csv.h"
#include "io/files/stl_writer.h"
#include "io/files/text_format.h"
#include "io/files/transform_json.h"
#include "io/files/triangle_mesh.h"
#include "io/live/chain_shape_setup.h"
#include "io/offline/recording_shapes.h"
#include "io/recording/recording_samples.h"
#include "io/sim/procedure_through_device.h"
#include "io/sim/simulation_files.h"
#include "ui/common/progress.h"
#include "ui/common/resource_paths.h"
#include "ui/common/simulation_setup.h"
#include "ui/demo/demo_calibration_step.h"
#include "ui/demo/demo_registration_step.h"
#include "ui/demo/demo_report.h"
#include "ui/demo/demo_run.h"
#include "ui/render/display_check.h"
#include "ui/render/mp4_writer.h"
#include "ui/render/paraview_state.h"
#include "ui/render/scene_instant.h"
#include "ui/render/scene_renderer.h"
#include "ui/render/signals_plot.h"

namespace flexnav {

namespace {

constexpr double kCalibrationSpeed = 10.0;  // the calibration session needs no real time: 60 s in 6
constexpr double kVideoFps = 8.0;           // of shapes 0.5 s apart: 4x real time
const std::string kAnatomy = "anatomy/EdinGCA_3D_00090/";

std::string colonPath() { return resourcePath(kAnatomy + "large_intestine_100k.stl"); }
std::string bodyPath() { return resourcePath(kAnatomy + "body.stl"); }
std::string planPath() { return resourcePath(kAnatomy + "large_intestine_path.json"); }

// H.264 MP4 plays in slides, web pages and messages; where FFmpeg has no libx264, Ogg Theora.
std::string replayVideoName() { return h264EncoderAvailable() ? "replay.mp4" : "replay.ogv"; }

void step(int number, const std::string& what) { std::cout << formatted("[%d/6] ", number) << what << std::endl; }

// What every step reads: the simulation and its result, the options, where the demo writes, the plan.
struct DemoRun {
  const PreparedSimulation& sim;
  const SimulationResult& result;
  const DemoOptions& demo;
  std::filesystem::path out;
  Polyline plan;  // the colon midline, in the model
};

// The replay: the recording's shapes with the look-ahead, as `flexnav shape` makes them, in the
// tracker's frame and in the model through the registration.
struct DemoReplay {
  RecordingShapes recording;
  std::vector<TimedShape> in_model;
};

// The colon that moves with the simulated loop, if one forms: its mesh and how its points move.
struct DemoColon {
  TriangleMesh mesh;
  std::optional<MovingLumen> lumen;
};

// The demo draws the colon mesh, which these would leave.
void checkDemoOptions(const SimulationOptions& sim_options) {
  if (!std::isnan(sim_options.entry_pitch_deg))
    throw std::invalid_argument("--entry-pitch-deg turns the path but not the colon it draws: use it with simulate");
  if (sim_options.bend_further != 0.0)
    throw std::invalid_argument("--bend-further bends the path but not the colon it draws: use it with simulate (the demo's loop moves both)");
  if (sim_options.scenario != "insertion") throw std::invalid_argument("the demo is an insertion: --scenario goes with simulate");
}

RecordingShapes replayShapes(const std::string& recording, double every_s) {
  RecordingShapeOptions options;
  options.settings.every_s = every_s;
  options.settings.look_ahead_s = kReplayLookAhead_s;
  return shapesOfRecording(recording, options);
}

std::optional<LoopTruth> loopTruth(const LoopFormingInsertionMotion* loop) {
  if (!loop) return std::nullopt;
  return loopTruthOf(*loop);
}

DemoColon movingColon(const PreparedSimulation& sim) {
  DemoColon colon{sim.loop ? readTriangleMesh(colonPath()) : TriangleMesh(), std::nullopt};
  if (sim.loop) colon.lumen.emplace(*sim.loop, colon.mesh.points);
  return colon;
}

void calibrationStep(const DemoRun& run, bool with_sensor_errors, DemoReport& report) {
  step(1, formatted("calibration: a %g s session of every sensor, streamed at %gx through the pty, recorded, calibrated",
                    kDemoCalibrationSession_s, kCalibrationSpeed));
  if (with_sensor_errors) report.calibration = calibrateThroughDevice(run.sim, kCalibrationSpeed, run.out);
  printCalibration(std::cout, report);
}

void registrationStep(const DemoRun& run, DemoReport& report) {
  step(2, "registration: the cradle's markers in the stereo camera, the skin fiducials with the tracked stylus");
  const Eigen::Isometry3d true_instrument_to_model = run.result.base_poses.front().second.isometry();
  report.registration = registerThroughTracker(run.sim.instrument, true_instrument_to_model, bodyPath(), run.plan,
                                               run.sim.settings.seed, run.out / "registration");
  printRegistration(std::cout, report);
}

void procedureStep(const DemoRun& run, DemoReport& report) {
  step(3, formatted("procedure: %g s streamed at %gx real time through the pty, the handle's pose from the optical tracker "
                    "over OpenIGTLink, recorded together", run.result.base_poses.back().first, run.demo.speed));
  report.recording = (run.out / "procedure.fnrec").string();
  const ChainShapeSetup setup = readChainShapeSetup((run.out / "sim" / "instrument.json").string(), report.calibration.calibration);
  const DemoRegistration& registration = report.registration;
  const DeviceRunSettings settings{run.demo.speed, report.recording, registration.true_transforms.getIsometry("ModelToTracker"),
                                   registration.transforms.get("TrackerToModel")};
  report.device = runThroughDevice(run.result, run.sim.settings, setup, settings);
  printDevice(std::cout, report);
}

// The live and replayed shapes against the truth: alone (in the tracker's frame, where the truth
// is taken by the true registration) and in the model through the registration.
DemoReplay shapeStep(const DemoRun& run, DemoReport& report) {
  step(4, "shape: live (as the device source made it) and replayed from the recording with the look-ahead");
  const Eigen::Isometry3d tracker_to_model = report.registration.transforms.getIsometry("TrackerToModel");
  const std::vector<TruthCentreline>& truth_in_model = run.result.centrelines;
  const std::vector<TruthCentreline> truth_in_tracker =
      transformedCentrelines(truth_in_model, report.registration.true_transforms.getIsometry("ModelToTracker"));
  report.shape_live = compareWithTruth(report.device.live, truth_in_tracker);
  report.shape_live_in_model = compareWithTruth(transformedShapes(report.device.live, tracker_to_model), truth_in_model);
  DemoReplay replay{replayShapes(report.recording, run.sim.settings.centreline_every_s), {}};
  const std::vector<TimedShape>& shapes = replay.recording.shapes;
  if (shapes.empty()) throw std::runtime_error(report.recording + ": no shape could be made (it ends in the cradle time)");
  report.shape_replay = compareWithTruth(shapes, truth_in_tracker);
  replay.in_model = transformedShapes(shapes, tracker_to_model);
  report.shape_replay_in_model = compareWithTruth(replay.in_model, truth_in_model);
  report.plan = tipOnPlan(replay.in_model, truth_in_model, run.plan);
  report.loops = formingLoopEvents(shapes, run.sim.instrument.sensorArcs_mm(), loopTruth(run.sim.loop));
  report.shapes_csv = (run.out / "shape.csv").string();
  writeShapeCsv(report.shapes_csv, replay.in_model);
  report.trust_live = summarizeTrust(report.device.live);
  report.trust_replay = summarizeTrust(shapes);
  printShape(std::cout, report);
  warnUntrusted(std::cerr, report.device.live, shapes);
  return replay;
}

// The paper's Fig. 3 for the tip's sensor: its recorded signals, calibrated, and its trajectory in
// the model as the replay has it, against the truth.
std::string figure3(const DemoReport& report, const std::vector<TimedShape>& replay_in_model, const DemoRun& run) {
  const int sensors = static_cast<int>(run.sim.instrument.sensors.size()), tip = sensors - 1;
  std::map<int, std::vector<ImuSample>> recorded = {{tip, samplesOfRecording(report.recording).at(tip)}};
  if (!report.calibration.calibration.empty())
    recorded = applyCalibration(readChainCalibration(report.calibration.calibration), std::move(recorded));
  SignalsPlotData data{formatted("sensor %d (the tip's)", tip), recorded.at(tip), {}, {}, {}};
  for (const TimedShape& s : replay_in_model) {
    const TruthPose* truth = truePoseAt(run.result, run.sim.settings.rate_hz, sensors, tip, s.t_s);
    if (!truth) break;
    data.trajectory_t_s.push_back(s.t_s);
    data.trajectory_mm.push_back(s.shape.sensor_positions_mm.back());
    data.true_trajectory_mm.push_back(truth->sensor_to_world.position_mm);
  }
  const std::string path = (std::filesystem::path(report.out) / "fig3_signals.png").string();
  writeFileAtomically(path, signalsPlotPng(data));
  return path;
}

// The colon as the simulated loop has left it at time t, written beside the report.
std::string movedColon(const DemoColon& colon, double t_s, const std::filesystem::path& out) {
  TriangleMesh moved = colon.mesh;
  moved.points = colon.lumen->pointsAt(t_s);
  const std::string path = (out / "colon_at_end.stl").string();
  writeStl(path, moved);
  return path;
}

// The same scene as a ParaView state, at the replay's last instant (the colon where the loop left it).
std::string paraviewState(const DemoReport& report, double t_s, const DemoColon& moving_colon) {
  const std::filesystem::path out = report.out;
  const std::string colon = moving_colon.lumen ? movedColon(moving_colon, t_s, out) : colonPath();
  // No transform: the recording carries its TrackerToModel, which the reader applies.
  ParaViewScene scene{report.recording, "", planPath(), {colon}, {bodyPath()}, t_s, (out / "scene.pvsm").string(),
                      (out / "paraview.png").string(), (out / "paraview.log").string()};
  const std::string why_not = writeParaViewState(scene);
  if (!why_not.empty()) {
    std::cout << "paraview: no state written: " << why_not << "\n";
    return "";
  }
  std::cout << "paraview: " << scene.state << " (File > Load State, the FlexNav plugin loaded), its picture " << scene.screenshot << "\n";
  return scene.state;
}

// One shape's instant into the video and, at a key frame, into its picture and the tip's view; the
// colon drawn where the loop pushed it then, so the scope stays inside it.
void drawInstant(const SceneInstant& instant, double t_s, bool key, const DemoColon& colon, SceneRenderer& scene,
               SceneRenderer& tip_view, ReplayPictures& pictures, const std::filesystem::path& out) {
  const int k = static_cast<int>(pictures.frames.size());
  const std::string png = key ? (out / formatted("frame_%03d.png", k)).string() : "";
  const std::vector<Eigen::Vector3f> colon_now = colon.lumen ? colon.lumen->pointsAt(t_s) : std::vector<Eigen::Vector3f>();
  if (colon.lumen) scene.moveOrgan(0, colon_now);
  scene.render(instant, png);
  if (!key) return;
  pictures.frames.push_back(png);
  pictures.tip_views.push_back((out / formatted("tip_view_%03d.png", k)).string());
  if (colon.lumen) tip_view.moveOrgan(0, colon_now);
  tip_view.render(instant, pictures.tip_views.back());
}

// Key frames evenly over the replay (the last one included), each also from the tip's own camera,
// and when asked every shape into the video.
ReplayPictures renderReplay(const DemoRun& run, const std::vector<TimedShape>& shapes, const TransformGraph& transforms,
                            const DemoColon& colon) {
  SceneSettings settings{{colonPath()}, run.plan, run.demo.width, run.demo.height, run.sim.instrument.radius_mm(),
                         CameraMode::kFixed, {bodyPath()}};
  SceneRenderer scene(settings);
  settings.camera = CameraMode::kTip;
  SceneRenderer tip_view(settings);
  ReplayPictures pictures;
  if (run.demo.video) {
    pictures.video = (run.out / replayVideoName()).string();
    scene.startVideo(pictures.video, kVideoFps);
  }
  const NamedTransform tracker_to_model = transforms.get("TrackerToModel");
  // The truth taken to the tracker by the registration's own ModelToTracker, so that drawn in the
  // model it is where it truly is: the white line shows the whole error, registration included.
  const std::vector<TruthCentreline> truth_drawn = transformedCentrelines(run.result.centrelines, transforms.getIsometry("ModelToTracker"));
  const std::vector<size_t> keys = keyFrameIndices(shapes.size(), run.demo.frames);
  const std::vector<std::optional<FormingLoop>> loops = formingLoopsOf(shapes, run.sim.instrument.sensorArcs_mm());
  const auto progress = terminalProgress("render");
  for (size_t i = 0; i < shapes.size(); ++i) {
    const TimedShape& s = shapes[i];
    const bool key = std::find(keys.begin(), keys.end(), i) != keys.end();
    if (!key && !run.demo.video) continue;
    const SceneInstant instant = sceneInstant(s, tracker_to_model, run.plan, truthAt(truth_drawn, s.t_s), true, loops[i]);
    drawInstant(instant, s.t_s, key, colon, scene, tip_view, pictures, run.out);
    if (progress) progress(static_cast<double>(i + 1) / static_cast<double>(shapes.size()));
  }
  scene.finish();
  tip_view.finish();
  return pictures;
}

void picturesStep(const DemoRun& run, const DemoReplay& replay, DemoReport& report) {
  step(5, formatted("pictures: %d key frames%s of the replay inside the colon", run.demo.frames, run.demo.video ? " and the video" : ""));
  const DemoColon colon = movingColon(run.sim);
  report.pictures = renderReplay(run, replay.recording.shapes, report.registration.transforms, colon);
  report.fig3 = figure3(report, replay.in_model, run);
  for (const std::string& p : report.pictures.frames) std::cout << "picture: " << p << "\n";
  for (const std::string& p : report.pictures.tip_views) std::cout << "the tip's view: " << p << "\n";
  std::cout << "figures: " << report.calibration.plot << (report.calibration.plot.empty() ? "" : ", ") << report.fig3 << "\n";
  if (!report.pictures.video.empty()) std::cout << "video: " << report.pictures.video << "\n";
  report.paraview = paraviewState(report, replay.recording.shapes.back().t_s, colon);
}

}  // namespace

void runDemo(const SimulationOptions& sim_options, const DemoOptions& demo) {
  checkDemoOptions(sim_options);
  ensureDisplay();
  const PreparedSimulation sim = prepareSimulation(sim_options);
  prepareOutputFolder(demo.out);
  DemoReport report;
  report.out = demo.out;
  report.speed = demo.speed;

  std::cout << sim.description << "\n";
  const SimulationResult result = runWithProgress(sim);
  const DemoRun run{sim, result, demo, demo.out, readPlannedPath(planPath())};
  writeSimulation((run.out / "sim").string(), result, sim.instrument, sim.settings);
  report.simulation = {(run.out / "sim").string(), result.sample_times, static_cast<int>(sim.instrument.sensors.size())};

  calibrationStep(run, sim_options.noise != "none", report);
  registrationStep(run, report);
  procedureStep(run, report);
  const DemoReplay replay = shapeStep(run, report);
  picturesStep(run, replay, report);

  step(6, "report");
  writeReport(report);
  std::cout << "report: " << (run.out / "report.json").string() << "\nsummary: " << (run.out / "summary.txt").string() << "\n";
}

}  // namespace flexnav
