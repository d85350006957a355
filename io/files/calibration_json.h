#pragma once
// Calibration files: one sensor triad (`flexnav calibrate`), a gyroscope bias
// (`calibrate --gyro`), or a whole chain (`calibrate --chain`), which the rest of the pipeline
// loads. Field names as docs/architecture.md ("Files") and docs/calibration.md give them.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/calibration/chain_calibration.h"
#include "core/calibration/gyro_bias.h"
#include "core/calibration/sensor_calibration.h"
#include "core/calibration/triad_calibration.h"

namespace flexnav {

nlohmann::json triadCalibrationJson(const TriadCalibrationReport& report);
nlohmann::json gyroBiasJson(const GyroBiasEstimate& estimate);
/// The triad part of a calibration file (model, offset, matrix, reference_norm); throws
/// std::runtime_error "FILE: reason" on a malformed file.
EllipsoidCalibration readTriadCalibration(const std::string& path);


/// The text of a chain calibration file (`calibrate --chain`): every sensor's report as fitted
/// from `input`, with local gravity `gravity_mps2`.
nlohmann::json chainCalibrationJson(const std::vector<SensorCalibrationReport>& reports, const std::string& input,
                                    double gravity_mps2);

/// A chain calibration file: {"sensors": [{"id", "accel", "gyro", "mag"}, ...]}.
std::map<int, SensorCalibration> readChainCalibration(const std::string& path);
/// The same from a file's text (a recording's header); errors name `source`.
std::map<int, SensorCalibration> parseChainCalibration(const std::string& text, const std::string& source);

/// The current time as ISO 8601 UTC, for the "date" field.
std::string utcNow();

}  // namespace flexnav
