#include <gtest/gtest.h>

#include <cmath>

#include "core/common/units.h"
#include "core/geometry/path_smoothing.h"

using namespace flexnav;

namespace {
// Two parallel legs 20 mm apart joined by a 10 mm-radius U-turn: a flexure no scope can take.
Polyline hairpin() {
  Polyline p;
  for (double x = 0.0; x <= 300.0; x += 1.0) p.emplace_back(x, 0.0, 0.0);
  for (double a = 0.0; a <= kPi; a += 0.02) p.emplace_back(300.0 + 10.0 * std::sin(a), 10.0 - 10.0 * std::cos(a), 0.0);
  for (double x = 300.0; x >= 0.0; x -= 1.0) p.emplace_back(x, 20.0, 0.0);
  return p;
}

}  // namespace

TEST(PathFit, WidensAHairpinToTheMinimumBendRadius) {
  const Polyline midline = hairpin();
  EXPECT_LT(minBendRadius(resampleUniform(midline, 1.0), 1.0, 10.0), 15.0);
  const FollowablePath path = fitFollowablePath(midline, 30.0);
  const Polyline points = path.knotPositions();
  EXPECT_GE(path.min_bend_radius_mm, 0.999 * 30.0);
  EXPECT_GE(minBendRadius(points, 1.0, 10.0), 0.99 * 30.0);
  // It swings wide of the hairpin (a 60 mm U-turn for a 20 mm one, with overshoot on the way
  // out), and follows the straight legs closely elsewhere.
  EXPECT_GT(path.max_deviation_mm, 20.0);
  EXPECT_LT(path.max_deviation_mm, 45.0);
  for (const auto& p : points) {
    if (p.x() < 200.0 && p.y() < 10.0) {
      EXPECT_LT(distanceToPolyline(p, midline), 0.5) << p.transpose();
    }
  }
  // Back on the return leg within about 150 mm of the turn.
  const Eigen::Vector3d end = points.back();
  EXPECT_LT(end.x(), 20.0);
  EXPECT_NEAR(end.y(), 20.0, 2.0);
  // The entry point stays where it was, and knots are 1 mm of arc apart (chords a hair less).
  EXPECT_LT((points.front() - midline.front()).norm(), 0.5);
  for (size_t i = 0; i + 1 < points.size(); ++i)
    ASSERT_NEAR((points[i + 1] - points[i]).norm(), 1.0, 1e-4);
}

TEST(PathFit, RefusesAPathTooShort) {
  EXPECT_THROW(fitFollowablePath({{0, 0, 0}, {5, 0, 0}}, 30.0), std::invalid_argument);
  EXPECT_THROW(resampleUniform({{0, 0, 0}}, 1.0), std::invalid_argument);
}
