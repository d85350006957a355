#include <gtest/gtest.h>

#include "core/sim/motion_profile.h"

using namespace flexnav;

TEST(MotionProfile, HoldsAndMinimumJerkMoves) {
  MotionProfile p(5.0);
  p.hold(1.0).move(10.0, 2.0).hold(1.0).move(-4.0, 1.0);
  EXPECT_DOUBLE_EQ(p.duration_s(), 5.0);
  EXPECT_DOUBLE_EQ(p.valueAt(-1.0), 5.0);
  EXPECT_DOUBLE_EQ(p.valueAt(0.5), 5.0);
  EXPECT_NEAR(p.valueAt(2.0), 10.0, 1e-12);  // half way through the move, by symmetry
  EXPECT_DOUBLE_EQ(p.valueAt(3.5), 15.0);
  EXPECT_DOUBLE_EQ(p.valueAt(9.0), 11.0);
  EXPECT_TRUE(p.isStill(0.5));
  EXPECT_FALSE(p.isStill(2.0));
  EXPECT_TRUE(p.isStill(3.5));
  // Velocity is zero at the ends of a move (C1 and, by construction, C2).
  const double h = 1e-5;
  EXPECT_NEAR((p.valueAt(1.0 + h) - p.valueAt(1.0)) / h, 0.0, 1e-6);
  EXPECT_NEAR((p.valueAt(3.0) - p.valueAt(3.0 - h)) / h, 0.0, 1e-6);
}
