#pragma once
// The demo's first step, as a user calibrates a chain before a procedure: the simulated
// calibration session of every sensor (the chain turned through orientations spread over the
// sphere, holding still in each) streamed by the virtual microcontroller over a pseudo-terminal,
// recorded as `flexnav record` does, calibrated as `flexnav calibrate --chain` does, and judged
// against the errors the simulator drew for those sensors.
#include <filesystem>
#include <string>
#include <vector>

#include "core/sim/calibration_truth.h"
#include "io/sim/virtual_device.h"
#include "io/live/stream_recorder.h"
#include "ui/common/simulation_setup.h"

namespace flexnav {

constexpr double kDemoCalibrationSession_s = 60.0;

struct DemoCalibration {
  std::string recording, calibration, plot;  // the files written
  double session_s = 0.0;
  VirtualDeviceCounts sent;
  StreamRecordingSummary recorded;
  std::vector<SensorCalibrationReport> reports;
  std::vector<SensorCalibrationError> errors;  // against the simulator's truth
  ChainCalibrationErrors spread;               // of those over the sensors
};

/// Streams at `speed` times real time; writes calibration.fnrec, calibration.json and the paper's
/// Fig. 2 of the first sensor's accelerometer (fig2_calibration.png) into `out`.
DemoCalibration calibrateThroughDevice(const PreparedSimulation& procedure, double speed, const std::filesystem::path& out);

}  // namespace flexnav
