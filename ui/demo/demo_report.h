#pragma once
// The demo's figures, every one computed in the run against the simulator's truth: the progress
// lines of each step, report.json and summary.txt.
#include <iosfwd>
#include <string>
#include <vector>

#include "core/shape/forming_loop_events.h"
#include "core/shape/shape_error.h"
#include "core/shape/shape_trust_report.h"
#include "core/shape/tip_on_plan.h"
#include "io/sim/procedure_through_device.h"
#include "ui/demo/demo_calibration_step.h"
#include "ui/demo/demo_registration_step.h"

namespace flexnav {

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
  TipOnPlan plan;                          // the replayed tip against the colon midline, in the model
  std::vector<FormingLoopEvent> loops;     // as the replay reports them, against the simulated loop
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
