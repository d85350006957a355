#pragma once
// An IMU chain CSV as the shape pipeline takes it (`shape`, `render --imu`): the samples per
// sensor, those read at their range's end marked by the instrument's raw scale, then the chain
// calibration applied where one is given.
#include <map>
#include <string>
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

/// `calibration_path` empty: the samples as they are. Throws the readers' errors (a missing
/// column, a malformed calibration, a sensor without one).
std::map<int, std::vector<ImuSample>> readCalibratedImuChain(const std::string& imu_csv, const std::string& instrument_path,
                                                             const std::string& calibration_path);

/// Whether `calibration_path` names a chain calibration that changes the samples (empty, or
/// identities only: false). Throws the reader's errors.
bool calibratesSamples(const std::string& calibration_path);

}  // namespace flexnav
