#include <gtest/gtest.h>

#include <cmath>

#include "core/common/units.h"
#include "core/geometry/curvature_curve.h"

using namespace flexnav;

namespace {
CurvatureCurve circle(double radius_mm, double spacing_mm, double turns) {
  const int knots = static_cast<int>(std::round(turns * 2 * kPi * radius_mm / spacing_mm)) + 1;
  return CurvatureCurve(Pose{}, spacing_mm, std::vector<Eigen::Vector2d>(knots, {0.0, 1.0 / radius_mm}));
}
}  // namespace

TEST(CurvatureCurve, ConstantCurvatureIsACircle) {
  const double r = 50.0;
  const CurvatureCurve c = circle(r, 1.0, 1.5);
  // Half a turn: the tangent reverses and the point is a diameter away along n1 (+y here).
  const Pose half = c.frameAt(kPi * r);
  EXPECT_NEAR((half.position_mm - Eigen::Vector3d(0, 2 * r, 0)).norm(), 0.0, 1e-3);
  EXPECT_NEAR((half.orientation * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-6);
  // A full turn comes back to the start.
  EXPECT_NEAR(c.frameAt(2 * kPi * r).position_mm.norm(), 0.0, 2e-3);
  EXPECT_NEAR(c.curvatureAt(10.0), 1.0 / r, 1e-12);
}

TEST(CurvatureCurve, ContinuousAcrossKnotsAndStraightOutside) {
  const CurvatureCurve c = circle(40.0, 4.0, 0.5);
  for (double knot = 4.0; knot < c.length_mm(); knot += 4.0) {
    const Pose a = c.frameAt(knot - 1e-6), b = c.frameAt(knot + 1e-6);
    EXPECT_LT((a.position_mm - b.position_mm).norm(), 3e-6);
    EXPECT_LT(a.orientation.angularDistance(b.orientation), 1e-6);
  }
  const Pose before = c.frameAt(-25.0);
  EXPECT_NEAR((before.position_mm - Eigen::Vector3d(-25, 0, 0)).norm(), 0.0, 1e-12);
  const Pose end = c.frameAt(c.length_mm());
  const Pose beyond = c.frameAt(c.length_mm() + 10.0);
  EXPECT_NEAR((beyond.position_mm - end.position_mm - 10.0 * (end.orientation * Eigen::Vector3d::UnitX())).norm(), 0.0, 1e-9);
}

TEST(CurvatureCurve, StepMatchesTheCurve) {
  const std::vector<Eigen::Vector2d> knots = {{0.0, 0.0}, {0.01, -0.02}, {0.03, 0.0}};
  const CurvatureCurve c(Pose{}, 5.0, knots);
  const Pose a = CurvatureCurve::step(Pose{}, knots[0], knots[1], 5.0, 5.0);
  const Pose b = CurvatureCurve::step(a, knots[1], knots[2], 5.0, 3.0);
  EXPECT_LT((c.frameAt(8.0).position_mm - b.position_mm).norm(), 1e-12);
  EXPECT_LT(c.frameAt(8.0).orientation.angularDistance(b.orientation), 1e-12);
  EXPECT_EQ(c.knotFrames().size(), 3u);
}
