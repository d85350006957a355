#pragma once
// The demo's figures, every one computed in the run against the simulator's truth: the progress
// lines of each step, report.json and summary.txt.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/shape/forming_loop.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_trust_report.h"
#include "ui/demo/demo_calibration_step.h"
#include "ui/demo/demo_device_run.h"
#include "ui/demo/demo_registration_step.h"

namespace flexnav {

struct PlanFigures {
  int times = 0;
  double tip_rms_mm = 0.0, tip_max_mm = 0.0;  // the registered tip's distance to the plan
  double true_tip_rms_mm = 0.0;               // the true tip's
  double last_tip_mm = 0.0, last_along_mm = 0.0;  // at the end: off the plan, how far along it
};

struct DemoLoopEvent {
  double reported_s = 0.0;  // when the replay first reported it
  FormingLoop loop;         // as reported then
  std::optional<double> true_start_s, true_tip_lag_mm;  // the simulator's, when a loop was simulated
  // While it was held: until when, the largest lag, and the lag's error against the truth's.
  double held_until_s = 0.0, largest_lag_mm = 0.0;
  std::optional<double> true_largest_lag_mm, lag_error_rms_mm, lag_error_max_mm;
};

struct ReplayPictures {
  std::vector<std::string> frames, tip_views;  // key frames: the scene, and the tip's own view
  std::string video;                           // empty: none
};

struct DemoReport {
  std::string out;
  struct {
    std::string folder;
    int sample_times = 0, sensors = 0;
  } simulation;
  DemoCalibration calibration;  // empty without sensor errors
  DemoRegistration registration;
  std::string recording;
  double speed = 1.0;  // of the procedure's stream
  DeviceRunResult device;
  ShapeError shape_live, shape_replay;                    // in the tracker's frame: the shape alone
  ShapeError shape_live_in_model, shape_replay_in_model;  // in the model, through the registration
  ShapeTrustSummary trust_live, trust_replay;             // how many shapes are not to be trusted, by their own estimate
  PlanFigures plan;
  std::vector<DemoLoopEvent> loops;
  std::string shapes_csv, fig3, paraview;  // paraview: the state, empty when none was written
  ReplayPictures pictures;
};

void printCalibration(std::ostream& out, const DemoReport& report);
void printRegistration(std::ostream& out, const DemoReport& report);
void printDevice(std::ostream& out, const DemoReport& report);
void printShape(std::ostream& out, const DemoReport& report);
/// One loud line per shape set (live, replay) with shapes not to be trusted; nothing when all are.
void warnUntrusted(std::ostream& out, const std::vector<TimedShape>& live, const std::vector<TimedShape>& replay);

/// report.json and summary.txt in report.out, together (both or neither).
void writeReport(const DemoReport& report);

}  // namespace flexnav
