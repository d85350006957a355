// The tip against the plan over a run (core/shape/tip_on_plan.h) on a straight plan along x: the
// distances are the tips' offsets from the x axis, the arc along it their x.
#include <gtest/gtest.h>

#include <cmath>

#include "core/shape/tip_on_plan.h"

using namespace flexnav;

namespace {

TimedShape shapeWithTip(double t_s, const Eigen::Vector3d& tip_mm) {
  TimedShape s;
  s.t_s = t_s;
  s.shape.centreline = {CentrelineSample{0.0, Eigen::Vector3d::Zero()}, CentrelineSample{10.0, tip_mm}};
  return s;
}

TruthCentreline truthWithTip(double t_s, const Eigen::Vector3d& tip_mm) {
  return {t_s, {CentrelinePoint{0.0, Eigen::Vector3d::Zero()}, CentrelinePoint{10.0, tip_mm}}};
}

}  // namespace

TEST(TipOnPlan, DistancesToAStraightPlanOverTheTimesWithATruthAndTheLastShapesPlace) {
  const Polyline plan{{0, 0, 0}, {100, 0, 0}};
  const std::vector<TimedShape> shapes{shapeWithTip(0.0, {10, 3, 0}), shapeWithTip(1.0, {20, 0, 4}),
                                       shapeWithTip(2.0, {30, 0, 0})};  // no truth at 2 s
  const std::vector<TruthCentreline> truth{truthWithTip(0.0, {10, 0, 0}), truthWithTip(1.0, {20, 1, 0})};
  const TipOnPlan f = tipOnPlan(shapes, truth, plan);
  EXPECT_EQ(f.times, 2);
  EXPECT_DOUBLE_EQ(f.tip_rms_mm, std::sqrt((9.0 + 16.0) / 2.0));
  EXPECT_DOUBLE_EQ(f.tip_max_mm, 4.0);
  EXPECT_DOUBLE_EQ(f.true_tip_rms_mm, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(f.last_tip_mm, 0.0);  // the last shape, with a truth or not
  EXPECT_DOUBLE_EQ(f.last_along_mm, 30.0);
}

TEST(TipOnPlan, NoTruthAtTheShapesTimesGivesNoFigures) {
  const TipOnPlan f = tipOnPlan({shapeWithTip(0.5, {10, 3, 0})}, {truthWithTip(0.0, {10, 0, 0})}, {{0, 0, 0}, {100, 0, 0}});
  EXPECT_EQ(f.times, 0);
  EXPECT_EQ(f.tip_rms_mm, 0.0);
  EXPECT_EQ(f.last_along_mm, 0.0);
}
