// flexnav render: a recording replayed off-screen as PNG frames of the instrument inside the
// patient's organ meshes, with the plan and a caption (time, the tip against the plan, loops),
// from a fixed, following or the tip's own camera.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <Eigen/Geometry>

#include "core/geometry/plan_progress.h"
#include "core/shape/loop_detection.h"
#include "io/files/atomic_file.h"
#include "io/files/input_paths.h"
#include "io/files/path_json.h"
#include "io/files/text_format.h"
#include "io/files/transform_json.h"
#include "io/live/recording_shapes.h"
#include "io/recording/recording.h"
#include "ui/commands.h"
#include "ui/display_check.h"
#include "ui/progress.h"
#include "ui/scene_renderer.h"

namespace flexnav {

namespace {

struct RenderOptions {
  std::string recording, instrument, calibration, plan, transform, video, out = "out/render", size = "1280x720", camera = "fixed";
  std::vector<std::string> meshes;
  double seconds = 0.0, fps = 10.0, cradle_s = 3.0;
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

// The shape moved into the model's frame (InstrumentToModel), with its caption.
SceneFrame sceneFrame(const TimedShape& shape, const Eigen::Isometry3d& to_model, const Polyline& plan) {
  SceneFrame frame;
  for (const auto& p : shape.shape.centreline) frame.centreline_mm.push_back(to_model * p.position_mm);
  for (const auto& p : shape.shape.sensor_positions_mm) frame.sensors_mm.push_back(to_model * p);
  frame.caption = formatted("FlexNav  t = %6.2f s", shape.t_s);
  if (plan.size() >= 2) {
    const PlanProgress tip = planProgress(plan, {frame.centreline_mm.back()});
    frame.caption += formatted("   tip %.1f mm off the plan, %.0f mm along, %.0f mm to go", tip.tip_distance_mm,
                               tip.tip_plan_arc_mm, tip.remaining_mm);
  }
  if (!detectLoops(shape.shape.centreline).empty()) frame.caption += "   LOOP";
  return frame;
}

Eigen::Isometry3d instrumentToModel(const std::string& path) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (!path.empty()) t.matrix() = readTransformJson(path);
  return t;
}

void runRender(const RenderOptions& o) {
  const auto [width, height] = parseSize(o.size);
  RecordingShapeOptions shape_options;
  shape_options.instrument_path = o.instrument;
  shape_options.calibration_path = o.calibration;
  shape_options.settings.every_s = 1.0 / o.fps;
  shape_options.settings.cradle_s = o.cradle_s;
  shape_options.settings.cradle_if_rested = true;  // a viewer, as the ParaView reader

  Eigen::Isometry3d to_model = instrumentToModel(o.transform);  // --transform, else the recording's own
  const Polyline plan = o.plan.empty() ? Polyline() : readPlannedPath(o.plan);
  RecordingReader{o.recording};  // its header: a file that is no recording fails before the display
  ensureDisplay();  // after the quick checks: without a display the run starts again under xvfb-run
  const RecordingShapes recorded = shapesOfRecording(o.recording, shape_options);
  if (recorded.shapes.empty()) throw std::runtime_error(o.recording + ": no shape could be made (it ends in the cradle time)");
  if (o.transform.empty() && recorded.instrument_to_model) to_model.matrix() = *recorded.instrument_to_model;
  prepareOutputFolder(o.out);
  SceneSettings scene{o.meshes, plan, width, height, 6.5, cameraMode(o.camera)};
  SceneRenderer renderer(scene);
  if (!o.video.empty()) {
    refuseOutputOverInput(o.video);
    renderer.startVideo(o.video, o.fps);
  }
  const double end_s = o.seconds > 0.0 ? recorded.shapes.front().t_s + o.seconds : INFINITY;
  const auto progress = terminalProgress("render");
  int frames = 0;
  for (const TimedShape& shape : recorded.shapes) {
    if (shape.t_s > end_s + 1e-9) break;
    const std::string png = (std::filesystem::path(o.out) / formatted("frame_%05d.png", frames++)).string();
    if (renderer.render(sceneFrame(shape, to_model, plan), png) < 1000) throw std::runtime_error(png + ": the rendered picture is blank");
    if (progress) progress(static_cast<double>(frames) / static_cast<double>(recorded.shapes.size()));
  }
  renderer.finishVideo();
  if (!o.video.empty()) std::cout << "video: " << o.video << "\n";
  std::cout << formatted("rendered %d frames (%.1f s of the recording at %g fps, %s camera) to %s\n", frames,
                         frames / o.fps, o.fps, o.camera.c_str(), o.out.c_str());
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* c = app.add_subcommand(
      "render", "Replay a recording off-screen: the instrument's shape, as the live pipeline makes it, inside\n"
      "the organ meshes (translucent), with the plan (a green line) and a caption (time, the tip's distance\n"
      "to the plan and how far along it, loops), one PNG per frame: DIR/frame_NNNNN.png");
  c->add_option("REC", o->recording, "recording from flexnav record")->required()->check(CLI::ExistingFile);
  c->add_option("--mesh", o->meshes, "organ or body mesh (STL, OBJ, PLY, ...; repeat for several)")->check(CLI::ExistingFile);
  c->add_option("--plan", o->plan, "planned path: midline JSON, Slicer curve .mrk.json or x,y,z CSV")->check(CLI::ExistingFile);
  c->add_option("--transform", o->transform, "InstrumentToModel transform JSON (flexnav register / frames)")->check(CLI::ExistingFile);
  c->add_option("--instrument", o->instrument, "instrument config (default: the recording's)")->check(CLI::ExistingFile);
  c->add_option("--calibration", o->calibration, "chain calibration (default: the recording's, if any)")->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "output folder")->capture_default_str();
  c->add_option("--video", o->video, "also an Ogg Theora video (.ogv) of the frames, at --fps");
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
