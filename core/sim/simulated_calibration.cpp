#include "core/sim/simulated_calibration.h"

#include "core/calibration/chain_calibration.h"
#include "core/common/units.h"
#include "core/sim/scenarios.h"

namespace flexnav {

namespace {

constexpr int kStillWindow = 25;  // samples, as `flexnav calibrate --chain` uses by default

SimulationResult simulatedTumble(const InstrumentConfig& instrument, const SimulationSettings& settings, double seconds) {
  return simulateChain(*makeCalibrationScenario(instrument, seconds, settings.seed), instrument, settings);
}

}  // namespace

std::vector<SensorCalibrationReport> simulatedTumbleReports(const InstrumentConfig& instrument,
                                                            const SimulationSettings& settings, double seconds) {
  return calibrateChainReports(bySensor(simulatedTumble(instrument, settings, seconds).imu), kStandardGravity_mps2, kStillWindow);
}

std::map<int, SensorCalibration> calibrateFromSimulatedTumble(const InstrumentConfig& instrument,
                                                              const SimulationSettings& settings, double seconds) {
  return calibrateChain(bySensor(simulatedTumble(instrument, settings, seconds).imu), kStandardGravity_mps2, kStillWindow);
}

}  // namespace flexnav
