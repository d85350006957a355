#pragma once
// The chain calibrated the way a user does before a procedure, for the simulator: the same
// sensors (same seed, so the same drawn errors) turned through orientations with still holds in
// the calibration scenario, then every sensor fitted (core/calibration/chain_calibration.h).
#include <map>
#include <vector>

#include "core/calibration/chain_calibration.h"
#include "core/calibration/sensor_calibration.h"
#include "core/sim/chain_simulator.h"

namespace flexnav {

/// The same as `flexnav calibrate --chain` reports it, per sensor in instrument order.
std::vector<SensorCalibrationReport> simulatedTumbleReports(const InstrumentConfig& instrument,
                                                            const SimulationSettings& settings, double seconds = 60.0);

std::map<int, SensorCalibration> calibrateFromSimulatedTumble(const InstrumentConfig& instrument,
                                                              const SimulationSettings& settings,
                                                              double seconds = 60.0);

}  // namespace flexnav
