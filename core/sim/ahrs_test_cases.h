#pragma once
// Simulated single-sensor cases for the AHRS beyond the slow-rotation suite: a magnet fixed to
// the sensor from mid-trial, a magnet the sensor passes, vibration, slow turns with a gyro bias
// about axes the suite does not use, fast turns with pauses. Each kind comes twice, differently:
// one case for choosing the AHRS's free constants (ahrs_selection.h), one held out of the choice
// to check it. All at 100 Hz with the ICM-20948's noise and 0.3 deg/s of gyro bias per axis
// (what a calibration leaves), each after 5 s still; scored from 3 s on.
#include <vector>

#include "core/orientation/orientation_trial.h"

namespace flexnav {

struct AhrsTestCase {
  OrientationTrial trial;
  bool for_choosing = false;  // else held out
};

std::vector<AhrsTestCase> ahrsTestCases();

/// The cases of one role, in order.
std::vector<OrientationTrial> ahrsTestTrials(bool for_choosing);

}  // namespace flexnav
