// flexnav calibrate: sensor calibration (paper section 2, eq. 1), one triad, a gyroscope
// bias, or a whole chain from one recording.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/calibration/chain_calibration.h"
#include "core/common/units.h"
#include "io/files/atomic_file.h"
#include "io/files/calibration_json.h"
#include "io/files/imu_csv.h"
#include "io/recording/recording_samples.h"
#include "ui/cli/calibration_report.h"
#include "ui/cli/commands.h"
#ifdef FLEXNAV_WITH_VTK
#include "ui/render/calibration_plot.h"
#include "ui/render/display_check.h"
#endif

namespace flexnav {

namespace {

struct CalibrateOptions {
  std::string input, out, columns, model = "full", sensor = "auto", plot;
  std::string accel_calibration, accel_columns = "ax,ay,az";
  double reference_norm = 0.0, full_scale = 0.0, gravity = kStandardGravity_mps2;
  bool gyro = false, chain = false, all_samples = false, still_only = false;
  int still_window = 25;
};

SensorKind kindFor(const CalibrateOptions& o, const std::vector<std::string>& columns) {
  if (o.sensor == "accel") return SensorKind::kAccelerometer;
  if (o.sensor == "mag") return SensorKind::kMagnetometer;
  if (o.sensor == "generic") return SensorKind::kGeneric;
  const char first = columns.front().empty() ? ' ' : columns.front().front();
  return first == 'a' ? SensorKind::kAccelerometer : first == 'm' ? SensorKind::kMagnetometer : SensorKind::kGeneric;
}

TriadCalibrationSettings triadSettings(const CalibrateOptions& o, const std::vector<std::string>& columns,
                                       const std::vector<Eigen::Vector3d>& raw) {
  TriadCalibrationSettings settings;
  settings.model = ellipsoidModelFromString(o.model);
  settings.kind = kindFor(o, columns);
  settings.reference_norm = o.reference_norm > 0.0 ? o.reference_norm : referenceNormOfUnits(settings.kind, raw);
  settings.full_scale = o.full_scale;
  settings.static_only = o.still_only || (settings.kind == SensorKind::kAccelerometer && !o.all_samples);
  settings.still_window = o.still_window;
  return settings;
}

// The field's dip angle from the still samples, with the accelerometer's calibration (--accel-calibration).
void addDipAngle(const CalibrateOptions& o, const CsvTable& table, const std::vector<Eigen::Vector3d>& mag,
                 const EllipsoidCalibration& mag_calibration, nlohmann::json& j) {
  const EllipsoidCalibration accel_cal = readTriadCalibration(o.accel_calibration);
  const std::vector<Eigen::Vector3d> accel = readTriads(table, splitCommaList(o.accel_columns));
  const StillFieldPairs still = stillFieldPairs(accel, accel_cal, mag, mag_calibration, o.still_window);
  const auto [dip, dip_std] = dipAngle_deg(still.accel, still.mag);
  j["dip_deg"] = dip;
  j["dip_std_deg"] = dip_std;
}

void runTriad(const CalibrateOptions& o) {
  const std::vector<std::string> columns = splitCommaList(o.columns.empty() ? "ax,ay,az" : o.columns);
  const CsvTable table = CsvTable::read(o.input);
  const std::vector<Eigen::Vector3d> raw = readTriads(table, columns);
  const TriadCalibrationSettings settings = triadSettings(o, columns, raw);
  const TriadCalibrationReport report = calibrateTriad(raw, settings);
  nlohmann::json j = triadCalibrationJson(report);
  j["input"] = o.input;
  j["columns"] = columns;
  if (settings.kind == SensorKind::kMagnetometer) j["field_magnitude"] = report.calibration.reference_norm;
  if (!o.accel_calibration.empty()) addDipAngle(o, table, raw, report.calibration, j);
#ifndef FLEXNAV_WITH_VTK
  if (!o.plot.empty()) throw std::invalid_argument("--plot needs FlexNav built with VTK (FLEXNAV_WITH_VTK=ON)");
#else
  if (!o.plot.empty()) ensureDisplay();
#endif
  OutputFiles outputs;  // the calibration and its plot: both or neither
  outputs.add(o.out).stream() << j.dump(2) << "\n";
#ifdef FLEXNAV_WITH_VTK
  if (!o.plot.empty()) outputs.add(o.plot).stream() << calibrationPlotPng(raw, report.calibration, o.input);
#endif
  outputs.commitAll();
  printTriadSummary(std::cout, report);
  if (!o.plot.empty()) std::cout << "plot: " << o.plot << "\n";
  std::cout << "wrote " << o.out << "\n";
}

void runGyro(const CalibrateOptions& o) {
  const std::vector<std::string> columns = splitCommaList(o.columns.empty() ? "gx,gy,gz" : o.columns);
  const GyroBiasEstimate bias = estimateGyroBias(readTriads(CsvTable::read(o.input), columns), o.still_window);
  nlohmann::json j = gyroBiasJson(bias);
  j["input"] = o.input;
  writeFileAtomically(o.out, j.dump(2) + "\n");
  printGyroSummary(std::cout, bias);
  std::cout << "wrote " << o.out << "\n";
}

void runChain(const CalibrateOptions& o) {
  const auto chain = isRecordingPath(o.input) ? samplesOfRecording(o.input) : readImuChain(CsvTable::read(o.input));
  if (chain.empty()) throw std::invalid_argument(o.input + ": no samples");
  const std::vector<SensorCalibrationReport> reports = calibrateChainReports(chain, o.gravity, o.still_window);
  const nlohmann::json j = chainCalibrationJson(reports, o.input, o.gravity);
  writeFileAtomically(o.out, j.dump(2) + "\n");
  printChainSummary(std::cout, reports);
  std::cout << "wrote " << o.out << "\n";
}

}  // namespace

void addCalibrateCommand(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* c = app.add_subcommand(
      "calibrate",
      "Calibrate sensors (paper eq. 1, Levenberg-Marquardt): one 3-axis sensor, calibrated =\n"
      "matrix * (raw - offset); --gyro: gyroscope bias from still periods; --chain: every sensor\n"
      "of an IMU chain recording (accelerometer, gyroscope, magnetometer)");
  c->add_option("--input", o->input, "CSV with a header line ('#' comments allowed); with --chain also a recording (.fnrec, from flexnav record with --instrument)")->required()->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "calibration JSON to write")->required();
  c->add_option("--columns", o->columns, "three column names (default ax,ay,az; gx,gy,gz with --gyro)");
  c->add_option("--model", o->model, "paper: per-axis offset and gain; full: offset and symmetric 3x3 matrix")
      ->check(CLI::IsMember({"paper", "full"}))->capture_default_str();
  c->add_option("--sensor", o->sensor, "accel, mag or generic (auto: from the first column's letter)")
      ->check(CLI::IsMember({"auto", "accel", "mag", "generic"}))->capture_default_str();
  c->add_option("--reference-norm", o->reference_norm, "known magnitude: local g, 1 for data in g, the field in uT "
                "(default: g for accelerometer data in g or m/s^2, else normalised)")->check(CLI::Range(1e-6, 1e7));
  c->add_option("--full-scale", o->full_scale, "sensor range in the data's units: samples at it are dropped "
                "(default: detect clipping)")->check(CLI::Range(1e-6, 1e7));
  c->add_flag("--all-samples", o->all_samples, "accelerometer: fit every sample, not only the still ones");
  c->add_flag("--still-only", o->still_only, "fit only the still samples (default for accelerometers)");
  c->add_option("--still-window", o->still_window, "samples per window of the still detector")
      ->check(CLI::Range(3, 100000))->capture_default_str();
  c->add_option("--plot", o->plot, "PNG: the samples on the fitted ellipsoid beside the reference sphere (paper Fig. 2)");
  c->add_option("--accel-calibration", o->accel_calibration, "magnetometer: an accelerometer calibration of the same "
                "sensor, to report the field's dip angle")->check(CLI::ExistingFile);
  c->add_option("--accel-columns", o->accel_columns, "accelerometer columns for the dip angle")->capture_default_str();
  c->add_flag("--gyro", o->gyro, "gyroscope bias from still periods (rad/s)");
  c->add_flag("--chain", o->chain, "every sensor of an IMU chain CSV (t,sensor,ax,...,mz)");
  c->add_option("--gravity", o->gravity, "local gravity for --chain (m/s^2, 9.7 to 9.9 on Earth)")->check(CLI::Range(9.7, 9.9))->capture_default_str();
  c->callback([o] {
    if (o->gyro && o->chain) throw std::invalid_argument("--gyro and --chain cannot be combined");
    if (o->gyro) runGyro(*o);
    else if (o->chain) runChain(*o);
    else runTriad(*o);
  });
}

}  // namespace flexnav
