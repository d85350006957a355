// The demo's scenario on the real colon midline: the path an instrument can follow, and the
// simulated chain on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/units.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"
#include "io/files/instrument_json.h"
#include "io/files/path_json.h"

using namespace flexnav;

namespace {
const std::string kResources = std::string(FLEXNAV_SOURCE_DIR) + "/resources/";

}  // namespace

TEST(DemoScenario, ColonPathIsFollowableAndStaysNearTheMidline) {
  const Polyline midline = readPathJson(kResources + "anatomy/EdinGCA_3D_00090/large_intestine_path.json");
  const InstrumentConfig scope = readInstrumentJson(kResources + "instruments/demo_colonoscope.json");
  const InsertionScenario s = makeInsertionScenario(midline, scope, 60.0, 30.0);
  EXPECT_GE(s.path.min_bend_radius_mm, 29.99);
  EXPECT_LT(s.path.rms_deviation_mm, 10.0);  // mm; the colon's lumen radius is about 20-30 mm
  EXPECT_LT(s.path.max_deviation_mm, 35.0);
  EXPECT_GT(s.final_tip_depth_mm, 1100.0);

  // Between knots too, the simulated shaft never bends sharper than the limit, and it stays
  // in the colon's lumen (radius about 20-30 mm) around the midline.
  double worst = 0.0, max_curvature = 0.0;
  for (double u = 0.0; u < s.motion->path().length_mm(); u += 2.5) {
    worst = std::max(worst, distanceToPolyline(s.motion->path().frameAt(u).position_mm, midline));
    max_curvature = std::max(max_curvature, s.motion->path().curvatureAt(u));
  }
  EXPECT_LT(worst, 35.0);
  EXPECT_LE(max_curvature, 1.0 / 30.0 + 1e-12);
}

TEST(DemoScenario, ChainOnTheColonKeepsItsSpacingAndStaysInRange) {
  const Polyline midline = readPathJson(kResources + "anatomy/EdinGCA_3D_00090/large_intestine_path.json");
  const InstrumentConfig scope = readInstrumentJson(kResources + "instruments/demo_colonoscope.json");
  const InsertionScenario s = makeInsertionScenario(midline, scope, 30.0, 30.0);
  SimulationSettings settings;  // ICM-20948 errors, 100 Hz
  settings.centreline_every_s = 1.0;
  const SimulationResult r = simulateChain(*s.motion, scope, settings);
  EXPECT_EQ(r.sample_times, 3001);
  EXPECT_EQ(r.imu.size(), 3001u * 32u);
  EXPECT_EQ(r.saturated_samples, 0);  // a colonoscope stays inside +-2 g and +-500 dps
  for (const TruthCentreline& c : r.centrelines) {
    Polyline line;
    for (const auto& p : c.points) line.push_back(p.position_mm);
    const std::vector<double> arc = cumulativeArcLength(line);
    EXPECT_NEAR(arc.back(), 1600.0, 0.05);
    for (size_t k = 0; k + 1 < scope.sensors.size(); ++k) {
      const Eigen::Vector3d a = r.poses[static_cast<size_t>(std::lround(c.t_s * 100)) * 32 + k].sensor_to_world.position_mm;
      EXPECT_NEAR((a - c.points[static_cast<size_t>(scope.sensors[k].arc_mm)].position_mm).norm(), 0.0, 1e-6);
    }
  }
}

TEST(DemoScenario, ASteepEntryTurnsThePathRigidlyAboutItsStart) {
  const Polyline colon = readPathJson(kResources + "anatomy/EdinGCA_3D_00090/large_intestine_path.json");
  const Polyline steep = withEntryPitch(colon, -65.0);
  ASSERT_EQ(steep.size(), colon.size());
  EXPECT_EQ(steep.front(), colon.front());
  const std::vector<double> arc = cumulativeArcLength(colon);
  const size_t lead = std::lower_bound(arc.begin(), arc.end(), 50.0) - arc.begin();
  const Eigen::Vector3d before = (colon[lead] - colon.front()).normalized(), after = (steep[lead] - steep.front()).normalized();
  EXPECT_NEAR(std::asin(after.z()) * kRadToDeg, -65.0, 1e-9);
  EXPECT_NEAR(std::atan2(after.y(), after.x()), std::atan2(before.y(), before.x()), 1e-9);  // the heading kept
  for (size_t i = 1; i < colon.size(); i += 97)  // rigid: every distance kept
    EXPECT_NEAR((steep[i] - steep[i - 1]).norm(), (colon[i] - colon[i - 1]).norm(), 1e-9);
  EXPECT_THROW(withEntryPitch(colon, 90.0), std::invalid_argument);
  EXPECT_THROW(withEntryPitch({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}, 10.0), std::invalid_argument);
}
