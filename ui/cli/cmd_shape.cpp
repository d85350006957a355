// flexnav shape: the instrument's whole shape over time from its IMU chain (docs/shape.md),
// with loop events, and its error when the simulator's truth is given.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/common/units.h"
#include "core/orientation/field_report.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_loops.h"
#include "core/shape/shape_pipeline.h"
#include "core/shape/shape_trust_report.h"
#include "io/files/atomic_file.h"
#include "io/files/calibrated_imu_chain.h"
#include "io/files/field_account_json.h"
#include "io/files/input_paths.h"
#include "io/files/instrument_json.h"
#include "io/files/pose_csv.h"
#include "io/files/shape_csv.h"
#include "io/files/text_format.h"
#include "ui/cli/commands.h"
#include "ui/common/progress.h"

namespace flexnav {

namespace {

struct ShapeOptions {
  std::string instrument, imu, base, out, calibration, sensors_out, loops_out, quality_out, summary_out, truth;
  std::string method = "smooth";
  double every_ms = 100.0, step_mm = 10.0, cradle_s = 3.0, look_ahead_s = kReplayLookAhead_s;
  bool no_memory = false, look_ahead_given = false;
};

// Per shape: the shaft's loops in view ("kind": "coil") and a loop forming or held ("forming":
// the tip lagging the handle, core/shape/forming_loop.h).
nlohmann::json loopsJson(const std::vector<TimedShape>& shapes, const std::vector<ShapeLoops>& loops) {
  nlohmann::json events = nlohmann::json::array();
  for (size_t i = 0; i < shapes.size(); ++i) {
    const double t = shapes[i].t_s;
    for (const LoopEvent& e : loops[i].coils)
      events.push_back({{"t", t}, {"kind", "coil"}, {"arc_from_mm", e.arc_from_mm}, {"arc_to_mm", e.arc_to_mm},
                        {"turning_deg", e.turning_deg}, {"crossing", e.crossing}, {"view", e.view}});
    if (const auto& loop = loops[i].forming)
      events.push_back({{"t", t}, {"kind", "forming"}, {"began_s", loop->began_s}, {"arc_from_mm", loop->arc_from_mm},
                        {"arc_to_mm", loop->arc_to_mm}, {"tip_lag_mm", loop->tip_lag_mm}, {"inserted_mm", loop->inserted_mm}});
  }
  return events;
}

// One line per forming loop: when it began and was first seen, the largest lag, where.
std::string formingLoopsText(const std::vector<TimedShape>& shapes, const std::vector<ShapeLoops>& loops) {
  std::string text;
  for (const FormingLoopSummary& s : formingLoopSummaries(shapes, loops))
    text += formatted("loop forming from %.1f s (seen at %.1f s): the tip lagged the handle by up to %.1f mm, "
                      "the shaft from %.0f to %.0f mm\n", s.began_s, s.seen_s, s.tip_lag_mm, s.arc_from_mm, s.arc_to_mm);
  return text;
}

ShapePipelineSettings shapeSettings(const ShapeOptions& o) {
  ShapePipelineSettings settings;
  settings.method = parseShapeMethod(o.method);
  settings.every_s = secondsOfMs(o.every_ms);
  settings.shape.step_mm = o.step_mm;
  settings.cradle_s = o.cradle_s;
  settings.samples_calibrated = calibratesSamples(o.calibration);
  settings.path_memory = !o.no_memory;
  if (o.look_ahead_given && o.look_ahead_s > 0.0 && !remembersPath(settings))
    throw std::invalid_argument("--look-ahead-s needs the smooth method with the path memory");
  settings.look_ahead_s = remembersPath(settings) ? o.look_ahead_s : 0.0;
  return settings;
}

// Per sensor, what its magnetometer did for the heading (null with the paper's method, which uses none).
nlohmann::json summaryJson(const InstrumentConfig& instrument, const ShapeRun& run) {
  nlohmann::json sensors = nlohmann::json::array();
  for (size_t i = 0; i < instrument.sensors.size(); ++i)
    sensors.push_back({{"sensor", instrument.sensors[i].id},
                       {"field", run.field.empty() ? nlohmann::json(nullptr) : fieldAccountJson(run.field[i])}});
  return {{"shapes", run.shapes.size()}, {"sensors", sensors}};
}

void printShapes(const ShapeOptions& o, const ShapePipelineSettings& settings, const std::vector<TimedShape>& shapes,
                 const std::vector<ShapeLoops>& loops, std::size_t loop_events, const ShapeError& error) {
  std::cout << formatted("%zu shapes (%s%s, every %g ms, %g mm steps) from t = %.2f to %.2f s; %zu loop events\n",
                         shapes.size(), o.method.c_str(),
                         settings.look_ahead_s > 0.0 ? formatted(", %g s look-ahead", settings.look_ahead_s).c_str() : "",
                         o.every_ms, o.step_mm, shapes.front().t_s, shapes.back().t_s, loop_events);
  std::cout << formingLoopsText(shapes, loops);
  std::cerr << untrustedShapesWarning(shapes);
  if (error.frames > 0)
    std::cout << formatted("against the truth at %d times: rms %.2f mm (max %.1f), tip rms %.2f mm (max %.1f)\n",
                           error.frames, error.rms_mm, error.max_mm, error.tip_rms_mm, error.tip_max_mm);
  std::cout << "wrote " << o.out << "\n";
}

void runShape(const ShapeOptions& o) {
  const InstrumentConfig instrument = readInstrumentJson(o.instrument);
  const ShapePipelineSettings settings = shapeSettings(o);
  const PoseTrack base = o.base.empty() ? PoseTrack() : readPoseTrackCsv(o.base);
  const auto samples = readCalibratedImuChain(o.imu, o.instrument, o.calibration);
  const std::vector<TruthCentreline> truth = o.truth.empty() ? std::vector<TruthCentreline>() : readCentrelinesCsv(o.truth);
  OutputFiles outputs;  // opened before the long part, placed together after it
  AtomicFile& shape_file = outputs.add(o.out);
  AtomicFile* sensors_file = o.sensors_out.empty() ? nullptr : &outputs.add(o.sensors_out);
  AtomicFile* loops_file = o.loops_out.empty() ? nullptr : &outputs.add(o.loops_out);
  AtomicFile* quality_file = o.quality_out.empty() ? nullptr : &outputs.add(o.quality_out);
  AtomicFile* summary_file = o.summary_out.empty() ? nullptr : &outputs.add(o.summary_out);

  const ShapeRun run = runShapes(instrument, samples, base, settings, terminalProgress("shape"));
  const std::vector<TimedShape>& shapes = run.shapes;
  const std::vector<ShapeLoops> loops = loopsOfShapes(shapes, instrument.sensorArcs_mm());
  const nlohmann::json events = loopsJson(shapes, loops);
  const ShapeError error = truth.empty() ? ShapeError() : compareWithTruth(shapes, truth);
  if (!truth.empty() && error.frames == 0)
    throw std::invalid_argument(o.truth + ": no shape time matches a time of the truth");
  shape_file.stream() << shapeCsv(shapes);
  if (sensors_file) sensors_file->stream() << sensorPositionsCsv(shapes, instrument);
  if (loops_file) loops_file->stream() << events.dump(2) << "\n";
  if (quality_file) quality_file->stream() << shapeQualityCsv(shapes);
  if (summary_file) summary_file->stream() << summaryJson(instrument, run).dump(2) << "\n";
  outputs.commitAll();
  printShapes(o, settings, shapes, loops, events.size(), error);
  std::cerr << chainFieldWarnings(instrument.sensorIds(), run.field);
}

// The outputs besides the shapes, each optional.
void addSideOutputs(CLI::App* c, ShapeOptions& o) {
  c->add_option("--sensors-out", o.sensors_out, "also write the sensors' positions: t,sensor,arc_mm,x_mm,y_mm,z_mm");
  c->add_option("--loops-out", o.loops_out, "also write the loop events as JSON, per shape: kind coil (the shaft "
                "looping in view: t, arc range, turning, view) or forming (the tip lagging the handle as a loop forms: t, "
                "began_s, arc range, tip_lag_mm, inserted_mm)");
  c->add_option("--quality-out", o.quality_out, "also write each shape's quality: t,trusted (0: the shape is "
                "doubted), tip_sigma_mm (the estimated error at the tip), doubts (why)");
  c->add_option("--summary-out", o.summary_out, "also write a JSON summary: shapes, and per sensor (sensor, field) "
                "what its magnetometer did for the heading: seconds the field was used, set aside and why, a verdict "
                "(ok, offset_found, follows_sensor, disturbed, disagrees, none, dead, saturated; docs/orientation.md)");
}

}  // namespace

void addShapeCommand(CLI::App& app) {
  auto o = std::make_shared<ShapeOptions>();
  CLI::App* c = app.add_subcommand(
      "shape", "The instrument's shape over time from its IMU chain: each sensor's orientation (AHRS), the\n"
      "cradle reference from the still start, and the centreline from the sensors' tangents and spacing,\n"
      "anchored at the base (fixed at the instrument's base pose, or tracked with --base).\n"
      "Writes t,arc_mm,x_mm,y_mm,z_mm (then tangent tx,ty,tz, normal nx,ny,nz, 1-sigma sigma_mm).");
  c->add_option("--instrument", o->instrument, "instrument config JSON")->required()->check(CLI::ExistingFile);
  c->add_option("--imu", o->imu, "IMU chain CSV t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz (m/s^2, rad/s, uT)")
      ->required()->check(CLI::ExistingFile);
  c->add_option("--base", o->base, "tracked base pose CSV t,x,y,z,qw,qx,qy,qz (mm)")->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "shape CSV")->required();
  c->add_option("--method", o->method, "smooth (one tangent field fitted to all sensors), arcs (constant "
                "curvature between sensors), links (straight links), paper (double-integrated sensor "
                "trajectories, eqs. 2-9, joined by a spline)")
      ->check(CLI::IsMember({"smooth", "arcs", "links", "paper"}))->capture_default_str();
  c->add_option("--every-ms", o->every_ms, "one shape every this many ms")->check(CLI::Range(0.1, 60000.0))->capture_default_str();
  c->add_option("--step-mm", o->step_mm, "centreline point spacing along the arc")->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  c->add_option("--calibration", o->calibration, "chain calibration JSON (flexnav calibrate --chain) applied first")
      ->check(CLI::ExistingFile);
  c->add_option("--cradle-s", o->cradle_s, "the instrument rests straight in its cradle (at the base pose) for "
                "this long at the start: every sensor's heading and mounting offset is taken out there; 0: none")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  c->add_flag("--no-memory", o->no_memory, "smooth: use only this instant's sensors, not the path memory (where the "
              "shaft has been, by the insertion depth from the tracked base: it fills the gaps between sensors)");
  c->add_option("--look-ahead-s", o->look_ahead_s, "smooth with the path memory: also use what the sensors see "
                "in the next this many s of the recording (the distal sensors pass where the tip was: its lumen is "
                "then known, not extrapolated); 0: the past only, as a live view gets it")
      ->check(CLI::Range(0.0, 600.0))->capture_default_str()
      ->each([o](const std::string&) { o->look_ahead_given = true; });
  addSideOutputs(c, *o);
  c->add_option("--truth", o->truth, "true centrelines t,arc_mm,x_mm,y_mm,z_mm (the simulator's "
                "truth_centreline.csv): print the error at equal arc")->check(CLI::ExistingFile);
  c->callback([o] { runShape(*o); });
}

}  // namespace flexnav
