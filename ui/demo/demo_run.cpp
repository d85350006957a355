// The demo: the main job on the embedded default, the whole system end to end. A simulated
// calibration session streamed through the device, recorded and calibrated (ui/demo_calibration_step.h);
// the registration of cradle and patient in the stereo camera's frame (ui/demo_registration_step.h);
// the procedure streamed through the live path with its tracked base (ui/demo_device_run.h);
// the live and replayed shapes judged against the truth; the replay rendered inside the
// translucent colon (97k triangles, moved where the simulated loop pushes it) and the body outline
// with the colon midline as the plan, to key frames and a video; report.json and summary.txt hold
// the figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/calibration/sensor_calibration.h"
#include "core/geometry/plan_progress.h"
#include "core/shape/forming_loop.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/shape_error.h"
#include "core/sim/moving_lumen.h"
#include "io/files/atomic_file.h"
#include "io/files/calibration_json.h"
#include "io/files/path_json.h"
#include "io/files/shape_csv.h"
#include "io/sim/simulation_files.h"
#include "io/files/text_format.h"
#include "io/files/triangle_mesh.h"
#include "io/live/chain_shape_setup.h"
#include "io/offline/recording_shapes.h"
#include "io/recording/recording_samples.h"
#include "ui/demo/demo_run.h"
#include "ui/demo/demo_calibration_step.h"
#include "ui/demo/demo_device_run.h"
#include "ui/demo/demo_registration_step.h"
#include "ui/demo/demo_report.h"
#include "ui/render/display_check.h"
#include "ui/render/paraview_state.h"
#include "ui/common/progress.h"
#include "ui/common/resource_paths.h"
#include "ui/render/scene_instant.h"
#include "ui/render/scene_renderer.h"
#include "ui/render/signals_plot.h"
#include "ui/common/simulation_setup.h"
#include "io/files/stl_writer.h"

namespace flexnav {

namespace {

constexpr double kCalibrationSpeed = 10.0;  // the calibration session needs no real time: 60 s in 6
constexpr double kVideoFps = 8.0;           // of shapes 0.5 s apart: 4x real time
const std::string kAnatomy = "anatomy/EdinGCA_3D_00090/";

void step(int number, const std::string& what) { std::cout << formatted("[%d/6] ", number) << what << std::endl; }

// The replay: the recording's shapes with the look-ahead, as `flexnav shape` makes them.
RecordingShapes replayShapes(const std::string& recording, double every_s) {
  RecordingShapeOptions options;
  options.settings.every_s = every_s;
  options.settings.look_ahead_s = kReplayLookAhead_s;
  return shapesOfRecording(recording, options);
}

std::vector<TruthCentreline> moved(std::vector<TruthCentreline> truth, const Eigen::Isometry3d& t) {
  for (TruthCentreline& c : truth)
    for (CentrelinePoint& p : c.points) p.position_mm = t * p.position_mm;
  return truth;
}

std::vector<TimedShape> moved(std::vector<TimedShape> shapes, const Eigen::Isometry3d& t) {
  for (TimedShape& s : shapes) {
    for (CentrelineSample& p : s.shape.centreline) {
      p.position_mm = t * p.position_mm;
      p.frame = t.linear() * p.frame;
    }
    for (Eigen::Vector3d& p : s.shape.sensor_positions_mm) p = t * p;
  }
  return shapes;
}

// The tip against the plan over the replay, in the model: where the registered shape puts it and
// where it truly is.
PlanFigures planFigures(const std::vector<TimedShape>& in_model, const std::vector<TruthCentreline>& truth, const Polyline& plan) {
  PlanFigures f;
  double sum = 0.0, true_sum = 0.0;
  for (const TimedShape& s : in_model) {
    const TruthCentreline* t = truthAt(truth, s.t_s);
    if (!t) continue;
    const double d = planProgress(plan, {s.shape.centreline.back().position_mm}).tip_distance_mm;
    const double true_d = planProgress(plan, {t->points.back().position_mm}).tip_distance_mm;
    sum += d * d;
    true_sum += true_d * true_d;
    f.tip_max_mm = std::max(f.tip_max_mm, d);
    ++f.times;
  }
  if (f.times == 0) return f;
  f.tip_rms_mm = std::sqrt(sum / f.times);
  f.true_tip_rms_mm = std::sqrt(true_sum / f.times);
  const PlanProgress last = planProgress(plan, {in_model.back().shape.centreline.back().position_mm});
  f.last_tip_mm = last.tip_distance_mm;
  f.last_along_mm = last.tip_plan_arc_mm;
  return f;
}

// Loops forming as the replay reports them (its shapes' slips along the lumen), each when first
// reported and followed while held, against the simulator's truth when it formed one.
std::vector<DemoLoopEvent> loopsFormed(const std::vector<TimedShape>& shapes, const std::vector<double>& arcs_mm,
                                       const LoopFormingInsertionMotion* truth) {
  std::vector<DemoLoopEvent> events;
  FormingLoopDetector detector;
  double squares = 0.0;
  int held = 0;
  for (const TimedShape& s : shapes) {
    const std::optional<FormingLoop> loop = detector.update(s.t_s, s.depth_mm, arcs_mm, s.slips_mm);
    if (!loop) continue;
    if (events.empty() || events.back().loop.began_s != loop->began_s) {
      events.emplace_back();
      events.back().reported_s = s.t_s;
      events.back().loop = *loop;
      squares = 0.0;
      held = 0;
      if (truth) {
        events.back().true_start_s = truth->loop().start_s;
        events.back().true_tip_lag_mm = truth->tipLag_mm(s.t_s);
      }
    }
    DemoLoopEvent& e = events.back();
    e.held_until_s = s.t_s;
    e.largest_lag_mm = std::max(e.largest_lag_mm, loop->tip_lag_mm);
    if (!truth) continue;
    const double true_lag = truth->tipLag_mm(s.t_s), error = std::abs(loop->tip_lag_mm - true_lag);
    e.true_largest_lag_mm = std::max(e.true_largest_lag_mm.value_or(0.0), true_lag);
    e.lag_error_max_mm = std::max(e.lag_error_max_mm.value_or(0.0), error);
    squares += error * error;
    e.lag_error_rms_mm = std::sqrt(squares / ++held);
  }
  return events;
}

// The paper's Fig. 3 for the tip's sensor: its recorded signals, calibrated, and its trajectory in
// the model as the replay has it, against the truth.
std::string figure3(const DemoReport& report, const std::vector<TimedShape>& replay_in_model, const SimulationResult& result,
                    const SimulationSettings& settings, int sensors) {
  const int tip = sensors - 1;
  std::map<int, std::vector<ImuSample>> recorded = {{tip, samplesOfRecording(report.recording).at(tip)}};
  if (!report.calibration.calibration.empty())
    recorded = applyCalibration(readChainCalibration(report.calibration.calibration), std::move(recorded));
  SignalsPlotData data{formatted("sensor %d (the tip's)", tip), recorded.at(tip), {}, {}, {}};
  for (const TimedShape& s : replay_in_model) {
    const auto n = static_cast<size_t>(std::lround(s.t_s * settings.rate_hz)) * sensors + tip;
    if (n >= result.poses.size()) break;
    data.trajectory_t_s.push_back(s.t_s);
    data.trajectory_mm.push_back(s.shape.sensor_positions_mm.back());
    data.true_trajectory_mm.push_back(result.poses[n].sensor_to_world.position_mm);
  }
  const std::string path = (std::filesystem::path(report.out) / "fig3_signals.png").string();
  writeFileAtomically(path, signalsPlotPng(data));
  return path;
}

std::string colonPath() { return resourcePath(kAnatomy + "large_intestine_100k.stl"); }

// The colon that moves with the simulated loop, if one forms: its mesh and how its points move.
struct DemoColon {
  TriangleMesh mesh;
  std::optional<MovingLumen> lumen;
};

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
  ParaViewScene scene{report.recording, "",
                      resourcePath(kAnatomy + "large_intestine_path.json"), {colon},
                      {resourcePath(kAnatomy + "body.stl")}, t_s, (out / "scene.pvsm").string(),
                      (out / "paraview.png").string(), (out / "paraview.log").string()};
  const std::string why_not = writeParaViewState(scene);
  if (!why_not.empty()) {
    std::cout << "paraview: no state written: " << why_not << "\n";
    return "";
  }
  std::cout << "paraview: " << scene.state << " (File > Load State, the FlexNav plugin loaded), its picture " << scene.screenshot << "\n";
  return scene.state;
}

// Key frames evenly over the replay (the last one included), each also from the tip's own camera,
// and when asked every shape into the video.
ReplayPictures renderReplay(const std::vector<TimedShape>& shapes, const std::vector<TruthCentreline>& truth_in_tracker,
                            const NamedTransform& tracker_to_model, const std::vector<double>& arcs_mm,
                            const DemoOptions& demo, double tube_radius_mm, const DemoColon& colon) {
  const Polyline plan = readPlannedPath(resourcePath(kAnatomy + "large_intestine_path.json"));
  SceneSettings settings{{colonPath()}, plan, demo.width, demo.height, tube_radius_mm, CameraMode::kFixed,
                         {resourcePath(kAnatomy + "body.stl")}};
  // The colon drawn where the loop pushed it: the scope stays inside it.
  const std::optional<MovingLumen>& lumen = colon.lumen;
  SceneRenderer renderer(settings);
  settings.camera = CameraMode::kTip;
  SceneRenderer tip_view(settings);
  const std::filesystem::path out = demo.out;
  ReplayPictures pictures;
  if (demo.video) {
    pictures.video = (out / "replay.ogv").string();
    renderer.startVideo(pictures.video, kVideoFps);
  }
  std::vector<size_t> keys;
  for (int k = 1; k <= demo.frames; ++k) keys.push_back(static_cast<size_t>(std::lround(static_cast<double>(k) * (shapes.size() - 1) / demo.frames)));
  FormingLoopDetector forming;
  const auto progress = terminalProgress("render");
  for (size_t i = 0; i < shapes.size(); ++i) {
    const TimedShape& s = shapes[i];
    const std::optional<FormingLoop> loop = forming.update(s.t_s, s.depth_mm, arcs_mm, s.slips_mm);
    const bool key = std::find(keys.begin(), keys.end(), i) != keys.end();
    if (!key && !demo.video) continue;
    const int k = static_cast<int>(pictures.frames.size());
    const std::string png = key ? (out / formatted("frame_%03d.png", k)).string() : "";
    const SceneInstant frame = sceneInstant(s, tracker_to_model, plan, truthAt(truth_in_tracker, s.t_s), true, loop);
    const std::vector<Eigen::Vector3f> colon_now = lumen ? lumen->pointsAt(s.t_s) : std::vector<Eigen::Vector3f>();
    if (lumen) renderer.moveOrgan(0, colon_now);
    renderer.render(frame, png);
    if (key) {
      pictures.frames.push_back(png);
      pictures.tip_views.push_back((out / formatted("tip_view_%03d.png", k)).string());
      if (lumen) tip_view.moveOrgan(0, colon_now);
      tip_view.render(frame, pictures.tip_views.back());
    }
    if (progress) progress(static_cast<double>(i + 1) / static_cast<double>(shapes.size()));
  }
  renderer.finish();
  tip_view.finish();
  return pictures;
}

}  // namespace

void runDemo(const SimulationOptions& sim_options, const DemoOptions& demo) {
  // The demo draws the colon mesh, which the path would leave.
  if (!std::isnan(sim_options.entry_pitch_deg))
    throw std::invalid_argument("--entry-pitch-deg turns the path but not the colon it draws: use it with simulate");
  if (sim_options.bend_further != 0.0)
    throw std::invalid_argument("--bend-further bends the path but not the colon it draws: use it with simulate (the demo's loop moves both)");
  if (sim_options.scenario != "insertion") throw std::invalid_argument("the demo is an insertion: --scenario goes with simulate");
  ensureDisplay();
  const PreparedSimulation sim = prepareSimulation(sim_options);
  prepareOutputFolder(demo.out);
  const std::filesystem::path out = demo.out;
  DemoReport report;
  report.out = demo.out;
  report.speed = demo.speed;

  std::cout << sim.description << "\n";
  const SimulationResult result = runWithProgress(sim);
  writeSimulation((out / "sim").string(), result, sim.instrument, sim.settings);
  report.simulation = {(out / "sim").string(), result.sample_times, static_cast<int>(sim.instrument.sensors.size())};

  step(1, formatted("calibration: a %g s session of every sensor, streamed at %gx through the pty, recorded, calibrated",
                    60.0, kCalibrationSpeed));
  if (sim_options.noise != "none") report.calibration = calibrateThroughDevice(sim, kCalibrationSpeed, out);
  printCalibration(std::cout, report);

  step(2, "registration: the cradle's markers in the stereo camera, the skin fiducials with the tracked stylus");
  const Pose& start = result.base_poses.front().second;
  const Eigen::Isometry3d base_to_model = Eigen::Translation3d(start.position_mm) * start.orientation;
  const Polyline plan = readPlannedPath(resourcePath(kAnatomy + "large_intestine_path.json"));
  report.registration = registerThroughTracker(sim.instrument, base_to_model, resourcePath(kAnatomy + "body.stl"), plan,
                                               sim.settings.seed, out / "registration");
  printRegistration(std::cout, report);
  const NamedTransform shapes_to_model = report.registration.transforms.get("TrackerToModel");
  Eigen::Isometry3d tracker_to_model;
  tracker_to_model.matrix() = shapes_to_model.matrix;

  step(3, formatted("procedure: %g s streamed at %gx real time through the pty, the handle's pose from the optical tracker "
                    "over OpenIGTLink, recorded together", result.base_poses.back().first, demo.speed));
  report.recording = (out / "procedure.fnrec").string();
  const ChainShapeSetup setup = readChainShapeSetup((out / "sim" / "instrument.json").string(), report.calibration.calibration);
  const DeviceRunSettings run_settings{demo.speed, report.recording, report.registration.true_model_to_tracker, shapes_to_model};
  report.device = runThroughDevice(result, sim.settings, setup, run_settings);
  printDevice(std::cout, report);

  step(4, "shape: live (as the device source made it) and replayed from the recording with the look-ahead");
  const std::vector<TruthCentreline> truth_in_tracker = moved(result.centrelines, report.registration.true_model_to_tracker);
  report.shape_live = compareWithTruth(report.device.live, truth_in_tracker);
  report.shape_live_in_model = compareWithTruth(moved(report.device.live, tracker_to_model), result.centrelines);
  const RecordingShapes replay = replayShapes(report.recording, sim.settings.centreline_every_s);
  if (replay.shapes.empty()) throw std::runtime_error(report.recording + ": no shape could be made (it ends in the cradle time)");
  report.shape_replay = compareWithTruth(replay.shapes, truth_in_tracker);
  const std::vector<TimedShape> replay_in_model = moved(replay.shapes, tracker_to_model);
  report.shape_replay_in_model = compareWithTruth(replay_in_model, result.centrelines);
  report.plan = planFigures(replay_in_model, result.centrelines, plan);
  report.loops = loopsFormed(replay.shapes, sim.instrument.sensorArcs_mm(), sim.loop);
  report.shapes_csv = (out / "shape.csv").string();
  writeShapeCsv(report.shapes_csv, replay_in_model);
  report.trust_live = summarizeTrust(report.device.live);
  report.trust_replay = summarizeTrust(replay.shapes);
  printShape(std::cout, report);
  warnUntrusted(std::cerr, report.device.live, replay.shapes);

  step(5, formatted("pictures: %d key frames%s of the replay inside the colon", demo.frames, demo.video ? " and the video" : ""));
  // The truth drawn where it is in the model, so the white line shows the whole error, registration included.
  const std::vector<TruthCentreline> truth_drawn = moved(result.centrelines, tracker_to_model.inverse());
  DemoColon colon{sim.loop ? readTriangleMesh(colonPath()) : TriangleMesh(), std::nullopt};
  if (sim.loop) colon.lumen.emplace(*sim.loop, colon.mesh.points);
  report.pictures = renderReplay(replay.shapes, truth_drawn, shapes_to_model, sim.instrument.sensorArcs_mm(), demo,
                                 0.5 * sim.instrument.diameter_mm, colon);
  report.fig3 = figure3(report, replay_in_model, result, sim.settings, static_cast<int>(sim.instrument.sensors.size()));
  for (const std::string& p : report.pictures.frames) std::cout << "picture: " << p << "\n";
  for (const std::string& p : report.pictures.tip_views) std::cout << "the tip's view: " << p << "\n";
  std::cout << "figures: " << report.calibration.plot << (report.calibration.plot.empty() ? "" : ", ") << report.fig3 << "\n";
  if (!report.pictures.video.empty()) std::cout << "video: " << report.pictures.video << "\n";

  report.paraview = paraviewState(report, replay.shapes.back().t_s, colon);

  step(6, "report");
  writeReport(report);
  std::cout << "report: " << (out / "report.json").string() << "\nsummary: " << (out / "summary.txt").string() << "\n";
}

}  // namespace flexnav
