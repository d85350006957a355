// Slow rotations no filter constant was chosen on (held_out_rotation.h), with the ICM-20948's
// noise and a 0.3 deg/s bias per axis that no rest reveals (no still start, or 2 s): the bias must
// be learnt in motion, from the inclination and heading corrections.
#include <gtest/gtest.h>

#include "tests/core/orientation/held_out_rotation.h"

using namespace flexnav;
using namespace flexnav::testing;

TEST(HeldOutRotation, BiasLearntInMotionKeepsEveryCaseWithin2Degrees) {
  const std::vector<HeldOutCase> cases = heldOutRotationCases();
  const std::vector<RotationCaseError> errors = runHeldOutRotation();
  ASSERT_EQ(errors.size(), 23u);
  double worst_steady = 0.0;
  for (size_t i = 0; i < errors.size(); ++i) {
    EXPECT_LT(errors[i].max_deg, 2.0) << errors[i].name;  // measured: 1.83 at worst (13.3 with the bias learnt at rest only)
    EXPECT_LT(errors[i].rms_deg, 0.9) << errors[i].name;  // 0.71
    if (cases[i].steady_turn) worst_steady = std::max(worst_steady, errors[i].max_deg);
  }
  EXPECT_LT(worst_steady, 1.8);  // 1.63 (5.7 before)
}
