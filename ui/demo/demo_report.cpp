#include "ui/demo/demo_report.h"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/percentile.h"
#include "io/files/atomic_file.h"
#include "io/files/text_format.h"

namespace flexnav {

namespace {

nlohmann::json trustJson(const ShapeTrustSummary& t) {
  return {{"shapes", t.shapes}, {"untrusted", t.untrusted}, {"first_untrusted_s", t.first_untrusted_s},
          {"worst_tip_sigma_mm", t.worst_tip_sigma_mm}, {"doubts", describeDoubts(t.doubts)}};
}

std::string trustLine(const char* name, const ShapeTrustSummary& t) {
  if (t.untrusted == 0) return formatted("%s: all %zu shapes trusted by their own estimate\n", name, t.shapes);
  return formatted("%s: %zu of %zu shapes NOT TO BE TRUSTED (from %.1f s, the tip up to %.0f mm off by their own estimate): %s\n",
                   name, t.untrusted, t.shapes, t.first_untrusted_s, t.worst_tip_sigma_mm, describeDoubts(t.doubts).c_str());
}

nlohmann::json spreadJson(const ErrorSpread& s) { return {{"max", s.max}, {"rms", s.rms}}; }

nlohmann::json calibrationJson(const DemoCalibration& c) {
  if (c.reports.empty()) return nullptr;
  const ChainCalibrationErrors& e = c.spread;
  return {{"sensors", c.reports.size()}, {"session_s", c.session_s},
          {"frames_sent", c.sent.frames_sent}, {"frames_recorded", c.recorded.stats.frames},
          {"frames_lost", c.recorded.stats.dropped_frames}, {"crc_errors", c.recorded.stats.crc_errors},
          {"accel_magnitude_error_pct", spreadJson(e.accel_pct)},
          {"accel_magnitude_error_uncalibrated_pct", spreadJson(e.raw_accel_pct)},
          {"mag_magnitude_error_pct", spreadJson(e.mag_pct)},
          {"mag_magnitude_error_uncalibrated_pct", spreadJson(e.raw_mag_pct)},
          {"gyro_bias_error_dps", spreadJson(e.gyro_bias_dps)},
          {"gyro_bias_uncalibrated_dps", spreadJson(e.raw_gyro_bias_dps)}};
}

nlohmann::json registrationJson(const RegistrationFigures& f) {
  nlohmann::json j = {{"predicted_tre_rms_mm", f.predicted_tre_rms_mm}, {"true_tre_rms_mm", f.true_tre_rms_mm},
                      {"true_tre_max_mm", f.true_tre_max_mm}, {"targets", f.targets}};
  if (f.fiducials > 0) {  // a registration of its own, not one composed of others
    j["fiducials"] = f.fiducials;
    j["fre_rms_mm"] = f.fre_rms_mm;
  }
  return j;
}

nlohmann::json errorJson(const ShapeError& e) {
  return {{"rms_mm", e.rms_mm}, {"tip_rms_mm", e.tip_rms_mm}, {"max_mm", e.max_mm}, {"tip_max_mm", e.tip_max_mm},
          {"tangent_rms_deg", e.tangent_rms_deg}, {"tangent_max_deg", e.tangent_max_deg}, {"times", e.frames}};
}

nlohmann::json loopsJson(const std::vector<FormingLoopEvent>& loops) {
  nlohmann::json list = nlohmann::json::array();
  for (const FormingLoopEvent& e : loops) {
    const FormingLoop& l = e.loop;
    list.push_back({{"reported_s", e.reported_s}, {"began_s", l.began_s}, {"arc_from_mm", l.arc_from_mm},
                    {"arc_to_mm", l.arc_to_mm}, {"tip_lag_mm", l.tip_lag_mm}, {"inserted_mm", l.inserted_mm}});
    if (e.true_start_s) list.back()["true_start_s"] = *e.true_start_s;
    if (e.true_tip_lag_mm) list.back()["true_tip_lag_mm"] = *e.true_tip_lag_mm;
    list.back()["held_until_s"] = e.held_until_s;
    list.back()["largest_lag_mm"] = e.largest_lag_mm;
    if (e.true_largest_lag_mm) list.back()["true_largest_lag_mm"] = *e.true_largest_lag_mm;
    if (e.lag_error_rms_mm) list.back()["lag_error_rms_mm"] = *e.lag_error_rms_mm;
    if (e.lag_error_max_mm) list.back()["lag_error_max_mm"] = *e.lag_error_max_mm;
  }
  return list;
}

nlohmann::json reportJson(const DemoReport& r) {
  const DeviceRunResult& d = r.device;
  nlohmann::json files = {{"simulation", r.simulation.folder}, {"calibration_recording", r.calibration.recording},
                          {"calibration", r.calibration.calibration}, {"fig2_calibration", r.calibration.plot},
                          {"fig3_signals", r.fig3}, {"paraview_state", r.paraview},
                          {"registration", r.registration.files}, {"recording", r.recording}, {"shapes", r.shapes_csv},
                          {"pictures", r.pictures.frames}, {"tip_views", r.pictures.tip_views}, {"video", r.pictures.video}};
  return {{"calibration", calibrationJson(r.calibration)},
          {"registration", {{"cradle_to_tracker", registrationJson(r.registration.cradle)},
                            {"model_to_tracker", registrationJson(r.registration.skin)},
                            {"instrument_to_model", registrationJson(r.registration.instrument_in_model)}}},
          {"device", {{"frames_sent", d.sent.frames_sent}, {"frames_received", d.received.stats.frames},
                      {"frames_lost", d.received.stats.dropped_frames}, {"crc_errors", d.received.stats.crc_errors},
                      {"base_poses", d.received.base.poses}, {"latency_p50_ms", percentile(d.latencies_ms, 0.5)},
                      {"latency_p99_ms", percentile(d.latencies_ms, 0.99)}, {"speed", r.speed}}},
          {"shape_live", errorJson(r.shape_live)}, {"shape_replay", errorJson(r.shape_replay)},
          {"shape_live_in_model", errorJson(r.shape_live_in_model)}, {"shape_replay_in_model", errorJson(r.shape_replay_in_model)},
          {"trust_live", trustJson(r.trust_live)}, {"trust_replay", trustJson(r.trust_replay)},
          {"plan", {{"tip_distance_rms_mm", r.plan.tip_rms_mm}, {"tip_distance_max_mm", r.plan.tip_max_mm},
                    {"true_tip_distance_rms_mm", r.plan.true_tip_rms_mm}, {"last_tip_distance_mm", r.plan.last_tip_mm},
                    {"last_along_plan_mm", r.plan.last_along_mm}, {"times", r.plan.times}}},
          {"loops_forming", loopsJson(r.loops)},
          {"files", files}};
}

}  // namespace

void printCalibration(std::ostream& out, const DemoReport& report) {
  const DemoCalibration& c = report.calibration;
  if (c.reports.empty()) {
    out << "calibration: none (the sensors have no errors: --noise none)\n";
    return;
  }
  const ChainCalibrationErrors& e = c.spread;
  out << formatted("calibration: %zu sensors, %llu frames recorded (%llu lost) to %s; against the simulator's truth, worst "
                   "sensor: accelerometer magnitude %.3f %% (uncalibrated %.2f %%), magnetometer %.3f %% (%.1f %%), gyro bias "
                   "left %.4f deg/s (%.3f); %s, %s\n",
                   c.reports.size(), static_cast<unsigned long long>(c.recorded.stats.frames),
                   static_cast<unsigned long long>(c.recorded.stats.dropped_frames), c.recording.c_str(), e.accel_pct.max,
                   e.raw_accel_pct.max, e.mag_pct.max, e.raw_mag_pct.max, e.gyro_bias_dps.max, e.raw_gyro_bias_dps.max,
                   c.calibration.c_str(), c.plot.c_str());
}

void printRegistration(std::ostream& out, const DemoReport& report) {
  const DemoRegistration& r = report.registration;
  for (const auto& [name, f] : {std::make_pair("cradle (stereo)", &r.cradle), std::make_pair("patient (stylus)", &r.skin)})
    out << formatted("registration %s: %d fiducials, FRE %.2f mm; TRE at %s: predicted %.2f mm rms, true %.2f mm rms (max %.2f)\n",
                     name, f->fiducials, f->fre_rms_mm, f->targets.c_str(), f->predicted_tre_rms_mm, f->true_tre_rms_mm,
                     f->true_tre_max_mm);
  out << formatted("registration instrument to model: TRE at %s: predicted %.2f mm rms, true %.2f mm rms (max %.2f)\n",
                   r.instrument_in_model.targets.c_str(), r.instrument_in_model.predicted_tre_rms_mm,
                   r.instrument_in_model.true_tre_rms_mm, r.instrument_in_model.true_tre_max_mm);
}

void printDevice(std::ostream& out, const DemoReport& report) {
  const DeviceRunResult& d = report.device;
  out << formatted("device: %llu frames sent, %llu received, %llu lost, %llu CRC errors, %llu base poses; live latency p50 %.2f ms, "
                   "p99 %.2f ms; recorded to %s\n",
                   static_cast<unsigned long long>(d.sent.frames_sent), static_cast<unsigned long long>(d.received.stats.frames),
                   static_cast<unsigned long long>(d.received.stats.dropped_frames),
                   static_cast<unsigned long long>(d.received.stats.crc_errors),
                   static_cast<unsigned long long>(d.received.base.poses), percentile(d.latencies_ms, 0.5),
                   percentile(d.latencies_ms, 0.99), report.recording.c_str());
}

void printShape(std::ostream& out, const DemoReport& report) {
  for (const auto& [name, e, m] : {std::make_tuple("live", &report.shape_live, &report.shape_live_in_model),
                                   std::make_tuple("replay", &report.shape_replay, &report.shape_replay_in_model)})
    out << formatted("%s: %.1f mm rms from the truth, tip %.1f mm rms, max %.1f mm, direction %.2f deg rms (%d times); in the "
                     "model through the registration %.1f mm rms, tip %.1f mm rms\n",
                     name, e->rms_mm, e->tip_rms_mm, e->max_mm, e->tangent_rms_deg, e->frames, m->rms_mm, m->tip_rms_mm);
  out << trustLine("live", report.trust_live) << trustLine("replay", report.trust_replay);
  out << formatted("plan: the tip %.1f mm rms from the colon midline (truly %.1f mm), %.1f mm at the end, %.0f mm along it; "
                   "shapes in %s\n",
                   report.plan.tip_rms_mm, report.plan.true_tip_rms_mm, report.plan.last_tip_mm, report.plan.last_along_mm,
                   report.shapes_csv.c_str());
  out << formatted("loops forming: %zu reported\n", report.loops.size());
  for (const FormingLoopEvent& e : report.loops) {
    out << formatted("  at %.1f s: began %.1f s, the tip lagging %.0f mm", e.reported_s, e.loop.began_s, e.loop.tip_lag_mm);
    if (e.true_start_s && e.true_tip_lag_mm)
      out << formatted(" (truly began %.1f s, lagging %.0f mm)", *e.true_start_s, *e.true_tip_lag_mm);
    out << formatted("; held until %.1f s, the largest lag %.0f mm", e.held_until_s, e.largest_lag_mm);
    if (e.true_largest_lag_mm && e.lag_error_rms_mm && e.lag_error_max_mm)
      out << formatted(" (truly %.0f mm; the lag's error %.1f mm rms, max %.1f mm)", *e.true_largest_lag_mm,
                       *e.lag_error_rms_mm, *e.lag_error_max_mm);
    out << "\n";
  }
}

void writeReport(const DemoReport& report) {
  std::ostringstream summary;
  summary << "FlexNav demo: every figure computed in this run against the simulator's truth\n\n";
  printCalibration(summary, report);
  printRegistration(summary, report);
  printDevice(summary, report);
  printShape(summary, report);
  summary << "pictures: " << report.pictures.frames.size() << " key frames and the tip's view of each in " << report.out
          << (report.pictures.video.empty() ? "" : ", the video " + report.pictures.video) << "\n";
  summary << "paraview: " << (report.paraview.empty() ? "no state (the plugin is not built)" : report.paraview) << "\n";
  const std::filesystem::path out = report.out;
  OutputFiles files;
  files.add((out / "report.json").string()).stream() << reportJson(report).dump(2) << "\n";
  files.add((out / "summary.txt").string()).stream() << summary.str();
  files.commitAll();
}

void warnUntrusted(std::ostream& out, const std::vector<TimedShape>& live, const std::vector<TimedShape>& replay) {
  for (const auto& [name, shapes] : {std::make_pair("LIVE", &live), std::make_pair("REPLAYED", &replay)}) {
    const std::string warning = untrustedShapesWarning(*shapes);
    if (warning.empty()) continue;
    // The demo forms a loop: only doubts beyond it say the run itself is wrong.
    if (untrustedBeyondLoops(summarizeTrust(*shapes))) out << "demo: THE " << name << " SHAPES ARE NOT TO BE TRUSTED; ";
    else out << "demo: " << name << " shapes: ";
    out << warning;
  }
}

}  // namespace flexnav
