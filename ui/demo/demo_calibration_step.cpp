#include "ui/demo/demo_calibration_step.h"

#include <atomic>

#include "core/common/units.h"
#include "core/sim/scenarios.h"
#include "io/sim/simulated_stream.h"
#include "io/sim/virtual_device_thread.h"
#include "io/files/atomic_file.h"
#include "io/files/calibration_json.h"
#include "io/files/instrument_json.h"
#include "io/recording/recording_samples.h"
#include "ui/render/calibration_plot.h"

namespace flexnav {

namespace {

constexpr int kStillWindow = 25;  // samples, `calibrate --chain`'s default
constexpr double kDeviceLinkTimeout_s = 5.0;

// The session through the pty into a recording, as `simulate --stream pty` and `record` would.
void streamAndRecord(const SimulationResult& session, const PreparedSimulation& procedure, double speed,
                     const std::string& recording, DemoCalibration& result) {
  VirtualDeviceSettings device;
  streamSimulation(device, session, procedure.instrument.sensors.size(), procedure.settings);
  device.speed = speed;
  device.link_path = uniqueDeviceLink("demo_calibration");
  VirtualDeviceThread microcontroller(device, kDeviceLinkTimeout_s);
  StreamRecordingOptions record;
  record.session.device = device.link_path;
  record.out_path = recording;
  record.session.instrument_json = instrumentToJson(procedure.instrument);
  const std::atomic<bool> stop{false};
  result.recorded = recordStream(record, stop);
  result.sent = microcontroller.finish();
}

// The paper's Fig. 2 for the first sensor's accelerometer: its raw samples on the fitted ellipsoid.
std::string figure2(const std::map<int, std::vector<ImuSample>>& samples, const SensorCalibrationReport& first) {
  std::vector<Eigen::Vector3d> accel;
  for (const ImuSample& s : samples.at(first.sensor)) accel.push_back(s.accel_mps2);
  return calibrationPlotPng(accel, first.accel.calibration,
                            "sensor " + std::to_string(first.sensor) + " accelerometer, the demo's calibration session");
}

}  // namespace

DemoCalibration calibrateThroughDevice(const PreparedSimulation& procedure, double speed, const std::filesystem::path& out) {
  DemoCalibration result;
  result.session_s = kDemoCalibrationSession_s;
  result.recording = (out / "calibration.fnrec").string();
  result.calibration = (out / "calibration.json").string();
  result.plot = (out / "fig2_calibration.png").string();
  const SimulationResult session = simulateChain(
      *makeCalibrationScenario(procedure.instrument, kDemoCalibrationSession_s, procedure.settings.seed), procedure.instrument, procedure.settings);
  streamAndRecord(session, procedure, speed, result.recording, result);
  const auto samples = samplesOfRecording(result.recording);
  result.reports = calibrateChainReports(samples, kStandardGravity_mps2, kStillWindow);
  result.errors = calibrationErrorsAgainstTruth(result.reports, session.sensor_errors, kStandardGravity_mps2,
                                                procedure.settings.earth.field_uT);
  result.spread = spreadOverSensors(result.errors);
  OutputFiles files;  // the calibration and its figure: both or neither
  files.add(result.calibration).stream() << chainCalibrationJson(result.reports, result.recording, kStandardGravity_mps2).dump(2) << "\n";
  files.add(result.plot).stream() << figure2(samples, result.reports.front());
  files.commitAll();
  return result;
}

}  // namespace flexnav
