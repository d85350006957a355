// flexnav render: a recording (or an IMU chain CSV) replayed off-screen as PNG frames of the
// instrument inside the patient's organ meshes and body outline, with the plan, the true shape
// where known and a caption (time, the tip against the plan, loops), from a fixed, following or the
// tip's own camera.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include "core/common/units.h"
#include "core/geometry/plan_progress.h"
#include "core/orientation/field_report.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_loops.h"
#include "core/shape/shape_pipeline.h"
#include "core/shape/shape_series.h"
#include "core/shape/shape_trust_report.h"
#include "io/files/atomic_file.h"
#include "io/files/calibrated_imu_chain.h"
#include "io/files/input_paths.h"
#include "io/files/instrument_json.h"
#include "io/files/path_json.h"
#include "io/files/pose_csv.h"
#include "io/files/shape_csv.h"
#include "io/files/text_format.h"
#include "io/files/transform_json.h"
#include "io/offline/recording_shapes.h"
#include "io/recording/recording.h"
#include "ui/cli/commands.h"
#include "ui/render/display_check.h"
#include "ui/common/progress.h"
#include "ui/render/scene_instant.h"
#include "ui/render/scene_renderer.h"
#include "ui/render/video_writer.h"

namespace flexnav {

namespace {

struct RenderOptions {
  std::string recording, imu, base, truth, instrument, calibration, plan, transform, video;
  std::string out = "out/render", size = "1280x720", camera = "fixed";
  std::vector<std::string> meshes, bodies;
  double seconds = 0.0, fps = 10.0, cradle_s = 3.0, look_ahead_s = kReplayLookAhead_s;
};

// What is drawn: the shapes over time, the registration they carry, the truth where known.
struct RenderInput {
  std::vector<TimedShape> shapes;
  std::optional<NamedTransform> shapes_to_model;
  std::vector<TruthCentreline> truth;
  bool tracked_base = false;  // the insertion depth means something
  std::vector<double> sensor_arcs_mm;  // of the instrument, for the loops forming
};

std::pair<int, int> parseSize(const std::string& text) {
  int width = 0, height = 0, used = 0;
  if (std::sscanf(text.c_str(), "%dx%d%n", &width, &height, &used) != 2 || used != static_cast<int>(text.size()) ||
      width < 64 || height < 64 || width > 8192 || height > 8192)
    throw std::invalid_argument("--size must be WIDTHxHEIGHT, 64 to 8192 each, e.g. 1280x720");
  return {width, height};
}

CameraMode cameraMode(const std::string& name) {
  return name == "follow" ? CameraMode::kFollow : name == "tip" ? CameraMode::kTip : CameraMode::kFixed;
}

NamedTransform instrumentToModel(const std::string& path) {
  return path.empty() ? NamedTransform{"InstrumentToModel", Eigen::Matrix4d::Identity()} : readNamedTransform(path, "InstrumentToModel");
}

ShapePipelineSettings shapeSettings(const RenderOptions& o) {
  ShapePipelineSettings settings;
  settings.every_s = periodOf_s(o.fps);
  settings.cradle_s = o.cradle_s;
  settings.cradle_if_rested = true;  // a viewer, as the ParaView reader
  return settings;
}

// A recording's shapes as a replay makes them (with its look-ahead; 0: as the live stream made them).
RenderInput recordingInput(const RenderOptions& o) {
  RecordingShapeOptions shape_options{o.instrument, o.calibration, shapeSettings(o)};
  shape_options.settings.look_ahead_s = o.look_ahead_s;
  RecordingShapes recorded = shapesOfRecording(o.recording, shape_options);
  if (recorded.shapes.empty()) throw std::runtime_error(o.recording + ": no shape could be made (it ends in the cradle time)");
  return {std::move(recorded.shapes), recorded.shapes_to_model, {}, false, recorded.sensor_arcs_mm};
}

// An IMU chain CSV's shapes as `flexnav shape` makes them (with its look-ahead: a replay).
RenderInput imuInput(const RenderOptions& o) {
  const InstrumentConfig instrument = readInstrumentJson(o.instrument);
  ShapePipelineSettings settings = shapeSettings(o);
  settings.look_ahead_s = o.look_ahead_s;
  settings.samples_calibrated = calibratesSamples(o.calibration);
  const PoseTrack base = o.base.empty() ? PoseTrack() : readPoseTrackCsv(o.base);
  const auto samples = readCalibratedImuChain(o.imu, o.instrument, o.calibration);
  ShapeRun run = runShapes(instrument, samples, base, settings, terminalProgress("shape"));
  std::cerr << chainFieldWarnings(instrument.sensorIds(), run.field);  // as `shape` says them
  RenderInput input{std::move(run.shapes), std::nullopt, {}, !o.base.empty(), instrument.sensorArcs_mm()};
  if (input.shapes.empty()) throw std::runtime_error(o.imu + ": no shape could be made (it ends in the cradle time)");
  if (!o.truth.empty()) input.truth = readCentrelinesCsv(o.truth);
  return input;
}

// A name of no video kind, or .mp4 where FFmpeg has no H.264 encoder: refused before the display starts.
void checkVideoName(const std::string& video) {
  if (video.empty()) return;
  try {
    videoKindOf(video);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--video ") + e.what());
  }
}

void checkInputChoice(const RenderOptions& o) {
  if (o.recording.empty() == o.imu.empty()) throw std::invalid_argument("give a recording REC or --imu CSV, not both");
  if (!o.imu.empty() && o.instrument.empty()) throw std::invalid_argument("--imu needs --instrument");
  if (o.imu.empty() && !(o.base.empty() && o.truth.empty()))
    throw std::invalid_argument("--base and --truth go with --imu (a recording carries its own base)");
}

void runRender(const RenderOptions& o) {
  checkInputChoice(o);
  checkVideoName(o.video);
  const auto [width, height] = parseSize(o.size);
  NamedTransform to_model = instrumentToModel(o.transform);  // --transform, else the recording's own
  const Polyline plan = o.plan.empty() ? Polyline() : readPlannedPath(o.plan);
  if (!o.recording.empty()) RecordingReader{o.recording};  // its header: a file that is no recording fails before the display
  ensureDisplay();  // after the quick checks: without a display the run starts again under xvfb-run
  SceneRenderer renderer(SceneSettings{o.meshes, plan, width, height, 6.5, cameraMode(o.camera), o.bodies});  // reads the meshes
  const RenderInput input = o.recording.empty() ? imuInput(o) : recordingInput(o);
  if (o.transform.empty() && input.shapes_to_model) to_model = *input.shapes_to_model;
  if (!o.video.empty()) {  // before the output folder: a video that cannot be written leaves nothing
    refuseOutputOverInput(o.video);
    renderer.startVideo(o.video, o.fps);
  }
  prepareOutputFolder(o.out);
  const std::size_t count = shapesWithin(input.shapes, o.seconds);
  const std::vector<std::optional<FormingLoop>> loops = formingLoopsOf(input.shapes, input.sensor_arcs_mm);
  const auto progress = terminalProgress("render");
  int frames = 0;
  std::string last_caption;
  for (std::size_t i = 0; i < count; ++i) {
    const TimedShape& shape = input.shapes[i];
    const std::string png = (std::filesystem::path(o.out) / formatted("frame_%05d.png", frames++)).string();
    const SceneInstant frame = sceneInstant(shape, to_model, plan, truthAt(input.truth, shape.t_s), input.tracked_base, loops[i]);
    renderer.render(frame, png);
    last_caption = frame.caption;
    if (progress) progress(static_cast<double>(frames) / static_cast<double>(input.shapes.size()));
  }
  renderer.finish();
  if (!o.video.empty()) std::cout << "video: " << o.video << "\n";
  std::cout << formatted("rendered %d frames (%.1f s of the recording at %g fps, %s camera) to %s\n", frames,
                         frames / o.fps, o.fps, o.camera.c_str(), o.out.c_str());
  std::replace(last_caption.begin(), last_caption.end(), '\n', ' ');
  std::cout << "last frame: " << last_caption << "\n";
  std::cerr << untrustedShapesWarning({input.shapes.begin(), input.shapes.begin() + frames});
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* c = app.add_subcommand(
      "render", "Replay a recording off-screen: the instrument's shape, as the live pipeline makes it, inside\n"
      "the organ meshes (translucent) and the body outline, with the plan (coloured ahead of the tip by the\n"
      "distance to go, grey behind) and a caption (time, the tip's distance to the plan and how far along it,\n"
      "loops), one PNG per frame: DIR/frame_NNNNN.png.\n"
      "Or the same from an IMU chain CSV (--imu, --instrument, --base) as flexnav shape makes it, with the\n"
      "true shape (--truth) as a white line");
  c->add_option("REC", o->recording, "recording from flexnav record")->check(CLI::ExistingFile);
  c->add_option("--imu", o->imu, "instead of REC: IMU chain CSV t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz (flexnav simulate's imu.csv)")
      ->check(CLI::ExistingFile);
  c->add_option("--base", o->base, "with --imu: tracked base pose CSV t,x,y,z,qw,qx,qy,qz (mm)")->check(CLI::ExistingFile);
  c->add_option("--truth", o->truth, "with --imu: true centrelines (truth_centreline.csv), drawn at the times they have")
      ->check(CLI::ExistingFile);
  c->add_option("--look-ahead-s", o->look_ahead_s, "each shape also uses what the sensors see in the next this many s, "
                "and the replay smoother's inclination (0: the past only, as live)")->check(CLI::Range(0.0, 600.0))->capture_default_str();
  c->add_option("--mesh", o->meshes, "organ mesh (STL, OBJ, PLY, ...; repeat for several)")->check(CLI::ExistingFile);
  c->add_option("--body", o->bodies, "body surface mesh, drawn as a faint outline for context (repeatable)")
      ->check(CLI::ExistingFile);
  c->add_option("--plan", o->plan, "planned path: midline JSON, Slicer curve .mrk.json or x,y,z CSV")->check(CLI::ExistingFile);
  c->add_option("--transform", o->transform, "InstrumentToModel transform JSON (flexnav register / frames)")->check(CLI::ExistingFile);
  c->add_option("--instrument", o->instrument, "instrument config (default: the recording's; needed with --imu)")->check(CLI::ExistingFile);
  c->add_option("--calibration", o->calibration, "chain calibration (default: the recording's, if any)")->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "output folder")->capture_default_str();
  c->add_option("--video", o->video, "also a video of the frames at --fps, of the kind its name says: .mp4 (H.264 by libx264, "
                "for slides, web pages and messages; odd sizes cropped to even), .ogv (Ogg Theora) or .avi (Motion JPEG)");
  c->add_option("--size", o->size, "picture size WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--seconds", o->seconds, "render only the first S seconds of shapes (0: all)")->check(CLI::Range(0.0, 86400.0));
  c->add_option("--fps", o->fps, "frames per second of the recording's time")->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  c->add_option("--camera", o->camera, "fixed, follow (centred on the tip) or tip (the endoscope's view)")
      ->check(CLI::IsMember({"fixed", "follow", "tip"}))->capture_default_str();
  c->add_option("--cradle-s", o->cradle_s, "cradle time at the start (a recording that moves at once goes without)")
      ->check(CLI::Range(0.0, 600.0))->capture_default_str();
  c->callback([o] { runRender(*o); });
}

}  // namespace flexnav
