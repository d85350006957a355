#pragma once
// What `flexnav calibrate` prints: short human-readable summaries of its results.
#include <ostream>
#include <vector>

#include "core/calibration/chain_calibration.h"

namespace flexnav {

void printTriadSummary(std::ostream& out, const TriadCalibrationReport& report);
void printGyroSummary(std::ostream& out, const GyroBiasEstimate& bias);
void printChainSummary(std::ostream& out, const std::vector<SensorCalibrationReport>& reports);

}  // namespace flexnav
