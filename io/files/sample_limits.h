#pragma once
// One rule for numbers read from sample files: finite and physically possible. `orient` once
// turned accelerations of 1e308 m/s^2 into NaN quaternions; a MEMS IMU saturates far below these
// bounds (16 g, 2000 deg/s, 4900 uT), so a value beyond them is a broken file, not a motion.
#include <cstddef>
#include <string>

#include "core/common/samples.h"

namespace flexnav {

constexpr double kMaxAccelMps2 = 1e4;   // about 1000 g
constexpr double kMaxGyroRadps = 1e3;   // about 57,000 deg/s
constexpr double kMaxFieldUt = 1e5;     // 20 times a MEMS magnetometer's full scale
constexpr double kMaxTimeS = 1e9;       // 31 years of recording
constexpr double kMaxTriadValue = 1e7;  // any unit calibrate reads: counts, g, m/s^2, uT

/// Throws std::runtime_error "SOURCE: row N: <what> is not a number" or "... is beyond <bound>".
/// A missing field (NaN) is allowed where `field_may_be_missing` says so.
void checkSampleRow(const ImuSample& sample, const std::string& source, std::size_t row, bool field_may_be_missing = false);

/// The same for a triad in calibrate's units (of unknown scale).
void checkTriadRow(const Eigen::Vector3d& triad, const std::string& source, std::size_t row);

}  // namespace flexnav
