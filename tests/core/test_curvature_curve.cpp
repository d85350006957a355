#include <gtest/gtest.h>

#include <cmath>

#include "core/curvature_curve.h"
#include "core/path_smoothing.h"
#include "core/units.h"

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

TEST(CurvatureCurve, ThroughPolylineReproducesIt) {
  // A helix (radius 40, pitch 60 per turn) sampled every 2 mm.
  Polyline helix;
  const double radius = 40.0, pitch = 60.0;
  const double step = 2.0 / std::hypot(2 * kPi * radius, pitch) * 2 * kPi;
  for (double a = 0.0; a < 4 * kPi; a += step)
    helix.emplace_back(radius * std::cos(a), radius * std::sin(a), pitch * a / (2 * kPi));
  const Polyline uniform = resampleUniform(helix, 2.0);
  const CurvatureCurve c = curvatureCurveThrough(uniform, 2.0, Eigen::Vector3d::UnitZ());
  double worst = 0.0;
  for (size_t i = 0; i < uniform.size(); ++i)
    worst = std::max(worst, (c.frameAt(2.0 * i).position_mm - uniform[i]).norm());
  EXPECT_LT(worst, 0.5);  // mm, over 540 mm of helix
}
