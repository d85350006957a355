// Shapes and truths into another frame (core/shape/transformed_shapes.h): a quarter turn about z
// and a shift, by hand.
#include <gtest/gtest.h>

#include "core/common/units.h"
#include "core/shape/transformed_shapes.h"

using namespace flexnav;

namespace {

Eigen::Isometry3d quarterTurnAndShift() {
  return Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(90.0 * kDegToRad, Eigen::Vector3d::UnitZ());
}

}  // namespace

TEST(TransformedShapes, PointsMoveAndTheCentrelinesFramesTurn) {
  TimedShape s;
  s.t_s = 4.0;
  s.shape.centreline = {CentrelineSample{5.0, Eigen::Vector3d(1, 0, 0)}};
  s.shape.sensor_positions_mm = {Eigen::Vector3d(0, 1, 0)};
  const std::vector<TimedShape> moved = transformedShapes({s}, quarterTurnAndShift());
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_DOUBLE_EQ(moved[0].t_s, 4.0);
  EXPECT_DOUBLE_EQ(moved[0].shape.centreline[0].arc_mm, 5.0);
  EXPECT_LT((moved[0].shape.centreline[0].position_mm - Eigen::Vector3d(1, 3, 3)).norm(), 1e-12);
  EXPECT_LT((moved[0].shape.centreline[0].frame.col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);  // the tangent, x, turned to y
  EXPECT_LT((moved[0].shape.sensor_positions_mm[0] - Eigen::Vector3d(0, 2, 3)).norm(), 1e-12);
}

TEST(TransformedShapes, TruthPointsMoveTheirArcsStay) {
  const std::vector<TruthCentreline> truth{{2.0, {CentrelinePoint{7.0, Eigen::Vector3d(0, 0, 1)}}}};
  const std::vector<TruthCentreline> moved = transformedCentrelines(truth, quarterTurnAndShift());
  EXPECT_DOUBLE_EQ(moved[0].t_s, 2.0);
  EXPECT_DOUBLE_EQ(moved[0].points[0].arc_mm, 7.0);
  EXPECT_LT((moved[0].points[0].position_mm - Eigen::Vector3d(1, 2, 4)).norm(), 1e-12);
}
