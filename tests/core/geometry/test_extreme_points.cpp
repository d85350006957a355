// The points farthest out along directions (core/geometry/extreme_points.h) and a polyline thinned
// to every n-th point (core/geometry/polyline.h), by hand.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/geometry/extreme_points.h"
#include "core/geometry/polyline.h"

using namespace flexnav;

TEST(ExtremePoints, TheFarthestFromTheBoundsCentreAlongEachDirection) {
  // The bounds run from (0, 0, 0) to (10, 4, 2): the centre is (5, 2, 1).
  const std::vector<Eigen::Vector3f> points{{0, 0, 0}, {10, 0, 0}, {0, 4, 0}, {0, 0, 2}, {5, 2, 1}};
  const std::vector<Eigen::Vector3d> far = farthestAlong(points, {{1, 0, 0}, {0, 2, 0}, {0, 0, 1}, {0, 0, -3}});
  ASSERT_EQ(far.size(), 4u);
  EXPECT_EQ(far[0], Eigen::Vector3d(10, 0, 0));
  EXPECT_EQ(far[1], Eigen::Vector3d(0, 4, 0));  // a direction need not be unit
  EXPECT_EQ(far[2], Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(far[3], Eigen::Vector3d(0, 0, 0));  // three at z = 0: the first of them
  EXPECT_THROW(farthestAlong({}, {{1, 0, 0}}), std::invalid_argument);
}

TEST(Polyline, EveryNthPointFromTheFirst) {
  Polyline line;
  for (int i = 0; i < 25; ++i) line.emplace_back(i, 0, 0);
  const Polyline tenth = everyNthPoint(line, 10);
  ASSERT_EQ(tenth.size(), 3u);
  EXPECT_EQ(tenth[1].x(), 10.0);
  EXPECT_EQ(tenth[2].x(), 20.0);
  EXPECT_EQ(everyNthPoint(line, 0).size(), 25u);
  EXPECT_TRUE(everyNthPoint({}, 10).empty());
}
