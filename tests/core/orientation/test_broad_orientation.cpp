// Orientation on real IMU data with optical ground truth: excerpts of two BROAD trials.
#include <gtest/gtest.h>

#include "core/orientation/ahrs.h"
#include "core/orientation/orientation_error.h"
#include "core/orientation/orientation_paper.h"
#include "io/files/orientation_csv.h"

using namespace flexnav;

namespace {
const std::string kBroad = std::string(FLEXNAV_SOURCE_DIR) + "/tests/data/broad/";

struct Scores {
  OrientationErrorRms ahrs, paper;
};

Scores score(const std::string& trial) {
  const CsvTable table = CsvTable::read(kBroad + trial + ".csv");
  const std::vector<ImuSample> samples = readNineAxis(table);
  const OrientationReference ref = readOrientationReference(table);
  return {orientationErrorRms(ahrsOrientations(samples), ref.orientation, ref.counts),
          orientationErrorRms(paperOrientation(samples, samplesWithin(samples, 1.0)), ref.orientation, ref.counts)};
}
}  // namespace

TEST(BroadOrientation, UndisturbedSlowRotation) {
  const Scores s = score("01_undisturbed_slow_rotation_A");
  EXPECT_GT(s.ahrs.samples, 5000);
  EXPECT_LT(s.ahrs.total_deg, 3.0);       // measured 2.50 on this excerpt (heading 2.49)
  EXPECT_LT(s.ahrs.inclination_deg, 0.4); // measured 0.18
  EXPECT_GT(s.paper.total_deg, 10.0);     // gyro integration alone drifts
}

TEST(BroadOrientation, HeadingSurvivesAStationaryMagnet) {
  const Scores s = score("28_disturbed_stationary_magnet_A");
  EXPECT_LT(s.ahrs.total_deg, 1.5);       // measured 1.01 on this excerpt
  EXPECT_LT(s.ahrs.heading_deg, 1.4);     // measured 0.92
  EXPECT_GT(s.paper.total_deg, 5.0);
}
