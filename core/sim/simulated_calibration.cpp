#include "core/sim/simulated_calibration.h"

#include "core/calibration/chain_calibration.h"
#include "core/common/units.h"
#include "core/sim/scenarios.h"

namespace flexnav {

std::map<int, SensorCalibration> calibrateFromSimulatedTumble(const InstrumentConfig& instrument,
                                                              const SimulationSettings& settings, double seconds) {
  constexpr int kStillWindow = 25;  // samples, as `flexnav calibrate --chain` uses by default
  const SimulationResult tumble =
      simulateChain(*makeCalibrationScenario(instrument, seconds, settings.seed), instrument, settings);
  return calibrateChain(bySensor(tumble.imu), kStandardGravity_mps2, kStillWindow);
}

}  // namespace flexnav
