// The demo's simulated registration rig: the stylus touching fiducials over a pseudo-terminal
// (io/sim/simulated_stylus.h) and the stereo camera over the cradle with its markers
// (io/sim/simulated_cradle_camera.h), against the points they were given.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/common/units.h"
#include "io/sim/simulated_cradle_camera.h"
#include "io/sim/simulated_stylus.h"

using namespace flexnav;

TEST(SimulatedStylus, EveryPointArrivesByLabelWithinItsLocalisationError) {
  FiducialSet touched;
  for (int k = 0; k < 5; ++k) {
    touched.labels.push_back("p" + std::to_string(k));
    touched.points_mm.emplace_back(100.0 * k, -50.0, 2000.0);
  }
  const FiducialSet got = touchedWithStylus(touched, 0.3, 7);
  ASSERT_EQ(got.labels, touched.labels);
  double squares = 0.0;
  for (size_t k = 0; k < got.points_mm.size(); ++k) {
    const double e = (got.points_mm[k] - touched.points_mm[k]).norm();
    EXPECT_LT(e, 2.0) << k;  // over 3.8 sigma of the 3D error would be 1 in 5,000
    squares += e * e;
  }
  EXPECT_GT(squares, 0.0);  // the stylus has an error
  EXPECT_EQ(touchedWithStylus(touched, 0.3, 7).points_mm, got.points_mm);  // seeded
}

TEST(SimulatedCradleCamera, TwoMetresFromTheCradlesMiddleTwentyDegreesOffItsNormal) {
  const InstrumentConfig scope = makeUniformChain("t", 1600, 13, 32, 50, 25);
  const Eigen::Isometry3d instrument_to_model(Eigen::Translation3d(10, 20, 30));
  const Eigen::Isometry3d camera = cradleCameraToModel(scope, instrument_to_model);
  const Eigen::Vector3d middle(810, 20, 30);
  EXPECT_NEAR((camera.translation() - middle).norm(), 2000.0, 1e-9);
  const Eigen::Vector3d forward = camera.linear().col(2);  // OpenCV: z looks forward
  EXPECT_LT((camera.translation() + 2000.0 * forward - middle).norm(), 1e-9);  // at the middle
  EXPECT_NEAR(std::acos(forward.dot(-Eigen::Vector3d::UnitZ())) / kDegToRad, 20.0, 1e-9);
  EXPECT_LT((camera.linear().col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-12);  // the image's x along the cradle
  EXPECT_NEAR(camera.linear().determinant(), 1.0, 1e-12);
}

TEST(SimulatedCradleCamera, TheSixMarkersAreSeenWhereTheyAre) {
  const InstrumentConfig scope = makeUniformChain("t", 1600, 13, 32, 50, 25);
  const FiducialSet markers = cradleMarkers(scope);
  ASSERT_EQ(markers.labels.size(), 6u);
  EXPECT_EQ(markers.labels.front(), "aruco_0");
  EXPECT_LT((markers.points_mm[0] - Eigen::Vector3d(96, -70, 0)).norm(), 1e-9);   // 6 % of 1600 mm
  EXPECT_LT((markers.points_mm[5] - Eigen::Vector3d(1504, 70, 0)).norm(), 1e-9);  // 94 %
  const Eigen::Isometry3d model_to_camera = cradleCameraToModel(scope, Eigen::Isometry3d::Identity()).inverse();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("flexnav_cradle_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<std::string> files;
  const FiducialSet in_camera = transformedFiducials(markers, model_to_camera);
  const FiducialSet seen = seenByStereo(in_camera, 3, dir, files);
  EXPECT_EQ(files.size(), 3u);
  for (const std::string& f : files) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  ASSERT_EQ(seen.labels.size(), 6u);
  const MatchedFiducials pairs = matchByLabel(in_camera, seen);
  for (size_t k = 0; k < pairs.moving.size(); ++k) EXPECT_LT((pairs.moving[k] - pairs.fixed[k]).norm(), 3.0) << pairs.labels[k];
  std::filesystem::remove_all(dir);
}
