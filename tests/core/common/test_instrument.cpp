#include <gtest/gtest.h>

#include "core/common/instrument.h"

using namespace flexnav;

namespace {
std::string validationError(const InstrumentConfig& c) {
  try {
    validateInstrument(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Instrument, UniformChainIsValid) {
  const InstrumentConfig c = makeUniformChain("demo", 1600, 13, 32, 50, 25);
  ASSERT_EQ(c.sensors.size(), 32u);
  EXPECT_DOUBLE_EQ(c.sensors.front().arc_mm, 25.0);
  EXPECT_DOUBLE_EQ(c.sensors.back().arc_mm, 1575.0);
  EXPECT_EQ(validationError(c), "");
}

TEST(Instrument, RefusesBadConfigsWithClearErrors) {
  const InstrumentConfig good = makeUniformChain("x", 1000, 10, 4, 100, 50);
  InstrumentConfig c = good;
  c.sensors.clear();
  EXPECT_NE(validationError(c).find("no sensors"), std::string::npos);
  c = good;
  std::swap(c.sensors[1].arc_mm, c.sensors[2].arc_mm);
  EXPECT_NE(validationError(c).find("strictly increasing"), std::string::npos);
  c = good;
  c.sensors.back().arc_mm = 1200;
  EXPECT_NE(validationError(c).find("outside the instrument"), std::string::npos);
  c = good;
  c.sensors[0].sensor_to_segment = Eigen::Quaterniond(2, 0, 0, 0);
  EXPECT_NE(validationError(c).find("unit quaternion"), std::string::npos);
  c = good;
  c.sensors[1].id = c.sensors[0].id;
  EXPECT_NE(validationError(c).find("duplicate id"), std::string::npos);
  c = good;
  c.length_mm = -1;
  EXPECT_NE(validationError(c).find("length_mm"), std::string::npos);
  c = good;
  c.base.orientation = Eigen::Quaterniond(0, 0, 0, 0);
  EXPECT_NE(validationError(c).find("base orientation"), std::string::npos);
}

TEST(Instrument, SensorsLieAlongXInTheCradleAndTheRadiusIsHalfTheDiameter) {
  const InstrumentConfig c = makeUniformChain("x", 1000, 10, 4, 100, 50);
  const std::vector<Eigen::Vector3d> straight = c.straightSensorPositions_mm();
  ASSERT_EQ(straight.size(), 4u);
  EXPECT_EQ(straight.front(), Eigen::Vector3d(650, 0, 0));
  EXPECT_EQ(straight.back(), Eigen::Vector3d(950, 0, 0));
  EXPECT_DOUBLE_EQ(c.radius_mm(), 5.0);
}

TEST(Pose, AsAnIsometryItMovesPointsAsTransformPointDoes) {
  const Pose pose{{1, 2, 3}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()))};
  const Eigen::Vector3d p(1, 0, 0);
  EXPECT_LT((pose.isometry() * p - Eigen::Vector3d(1, 3, 3)).norm(), 1e-12);
  EXPECT_LT((pose.isometry() * p - pose.transformPoint(p)).norm(), 1e-12);
}
