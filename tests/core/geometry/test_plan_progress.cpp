// The instrument against a planned path: distances and arcs on a plan whose answers are known.
#include <gtest/gtest.h>

#include "core/geometry/plan_progress.h"

using namespace flexnav;

TEST(PlanProgress, DistanceArcAndWhatRemainsOnAnLShapedPlan) {
  // 100 mm along x, then 50 mm along y: 150 mm in all.
  const Polyline plan = {{0, 0, 0}, {100, 0, 0}, {100, 50, 0}};
  // An instrument 3 mm beside the first leg, its tip 4 mm past the corner's inside, 20 mm up the second leg.
  const Polyline instrument = {{10, 3, 0}, {60, -3, 0}, {96, 20, 0}};
  const PlanProgress p = planProgress(plan, instrument);
  ASSERT_EQ(p.distance_mm.size(), 3u);
  EXPECT_NEAR(p.distance_mm[0], 3.0, 1e-12);
  EXPECT_NEAR(p.plan_arc_mm[0], 10.0, 1e-12);
  EXPECT_NEAR(p.distance_mm[1], 3.0, 1e-12);
  EXPECT_NEAR(p.plan_arc_mm[1], 60.0, 1e-12);
  EXPECT_NEAR(p.tip_distance_mm, 4.0, 1e-12);
  EXPECT_NEAR(p.tip_plan_arc_mm, 120.0, 1e-12);
  EXPECT_NEAR(p.plan_length_mm, 150.0, 1e-12);
  EXPECT_NEAR(p.remaining_mm, 30.0, 1e-12);
}

TEST(PlanProgress, PointsBeyondTheEndsTakeTheEnds) {
  const Polyline plan = {{0, 0, 0}, {100, 0, 0}};
  const PlanProgress p = planProgress(plan, {{-30, 40, 0}, {130, 0, 0}});
  EXPECT_NEAR(p.distance_mm[0], 50.0, 1e-12);
  EXPECT_NEAR(p.plan_arc_mm[0], 0.0, 1e-12);
  EXPECT_NEAR(p.tip_distance_mm, 30.0, 1e-12);
  EXPECT_NEAR(p.remaining_mm, 0.0, 1e-12);
}

TEST(PlanProgress, APlanOfOnePointOrNoInstrumentIsRefused) {
  EXPECT_THROW(planProgress({{0, 0, 0}}, {{1, 1, 1}}), std::invalid_argument);
  EXPECT_THROW(planProgress({{0, 0, 0}, {1, 0, 0}}, {}), std::invalid_argument);
}
