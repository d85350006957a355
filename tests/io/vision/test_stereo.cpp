// Stereo calibration, detection and triangulation against the virtual stereo camera's truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "io/vision/image_file.h"
#include "io/vision/stereo_calibration.h"
#include "io/vision/stereo_triangulation.h"
#include "io/sim/synthetic_stereo.h"

using namespace flexnav;

namespace {

Eigen::Isometry3d pose(double rx, double ry, double rz, const Eigen::Vector3d& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = (Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX())).toRotationMatrix();
  p.translation() = t;
  return p;
}

// Six 40 mm markers on a tilted plane about 1 m in front of the cameras.
std::vector<SyntheticMarker> markersAtOneMetre() {
  std::vector<SyntheticMarker> markers;
  const Eigen::Isometry3d plane = pose(0.35, -0.25, 0.1, {60, 0, 1000});
  for (int k = 0; k < 6; ++k)
    markers.push_back({k, plane * pose(0, 0, 0.3 * k, {(k % 3 - 1) * 110.0, (k / 3 - 0.5) * 120.0, 0}), 40.0});
  return markers;
}

}  // namespace

TEST(StereoCalibration, SyntheticChessboardsGiveSubHalfPixelRms) {
  const StereoRig truth = syntheticRig();
  std::vector<cv::Mat> left, right;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> tilt(-0.45, 0.45), shift(-120, 120), depth(750, 1150);
  for (int i = 0; i < 8; ++i) {
    const RenderedPair pair = renderChessboard(truth, {9, 6}, 30.0,
                                               pose(tilt(rng), tilt(rng), 0.2 * tilt(rng), {shift(rng) - 120, 0.6 * shift(rng) - 75, depth(rng)}),
                                               2.0, 10 + i);
    left.push_back(pair.left);
    right.push_back(pair.right);
  }
  const StereoRig rig = calibrateStereo(left, right, {{9, 6}, 30.0});
  EXPECT_GE(rig.pairs_used, 7);
  EXPECT_LE(rig.rms_px, 0.5);
  EXPECT_NEAR(cv::norm(rig.T), 120.0, 0.6);                           // mm
  EXPECT_NEAR(rig.K_left.at<double>(0, 0), 1400.0, 0.005 * 1400.0);  // px
  EXPECT_LT(cv::norm(rig.R - cv::Mat::eye(3, 3, CV_64F)), 0.005);
}

TEST(StereoCalibration, RefusesTooFewUsablePairs) {
  const StereoRig truth = syntheticRig();
  const cv::Mat blank(240, 320, CV_8U, cv::Scalar(128));
  EXPECT_THROW(calibrateStereo({blank, blank, blank}, {blank, blank, blank}, {{9, 6}, 30.0}), std::invalid_argument);
  EXPECT_THROW(calibrateStereo({blank}, {}, {{9, 6}, 30.0}), std::invalid_argument);
}

TEST(StereoTriangulation, ArucoMarkersAtOneMetre) {
  const StereoRig rig = syntheticRig();
  const auto markers = markersAtOneMetre();
  const RenderedPair pair = renderArucoMarkers(rig, markers, 2.0, 3);
  const auto observations = observeMarkers(pair.left, pair.right, rig, MarkerKind::kAruco);
  ASSERT_EQ(observations.size(), markers.size());
  const auto found = triangulateMarkers(observations, rig);
  double sum_squares = 0.0;
  for (size_t k = 0; k < found.size(); ++k) {
    EXPECT_EQ(found[k].label, "aruco_" + std::to_string(k));
    sum_squares += (found[k].position_mm - markerCentre(markers[k])).squaredNorm();
    EXPECT_LT(found[k].reprojection_rms_px, 0.5);
  }
  const double rms_mm = std::sqrt(sum_squares / found.size());
  RecordProperty("aruco_rms_mm", std::to_string(rms_mm));
  EXPECT_LT(rms_mm, 1.0);
}

TEST(StereoTriangulation, CornerNoiseGivesNoMoreThanTheDepthFormulaPredicts) {
  // 0.2 px of noise on every detected corner; depth error of one corner dZ = Z^2 dd / (f B) with
  // dd = 0.2 sqrt(2) px (both images); a marker averages 4 corners.
  const StereoRig rig = syntheticRig();
  const auto markers = markersAtOneMetre();
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.2);
  double sum_squares = 0.0, depth_sum_squares = 0.0, predicted_sum_squares = 0.0;
  int count = 0;
  for (int trial = 0; trial < 200; ++trial)
    for (const auto& m : markers) {
      MarkerObservation o{"m", {}, {}};
      for (const auto& c : markerCorners(m)) {
        const cv::Point2d l = projectLeft(rig, c), r = projectRight(rig, c);
        o.left.emplace_back(static_cast<float>(l.x + noise(rng)), static_cast<float>(l.y + noise(rng)));
        o.right.emplace_back(static_cast<float>(r.x + noise(rng)), static_cast<float>(r.y + noise(rng)));
      }
      const Eigen::Vector3d truth = markerCentre(m);
      const Eigen::Vector3d error = triangulateMarkers({o}, rig).front().position_mm - truth;
      sum_squares += error.squaredNorm();
      depth_sum_squares += std::pow(error.dot(truth.normalized()), 2);  // along the line of sight
      const double dz = truth.z() * truth.z() * 0.2 * std::sqrt(2.0) / (1400.0 * 120.0) / 2.0;
      predicted_sum_squares += dz * dz;
      ++count;
    }
  const double measured = std::sqrt(sum_squares / count), depth = std::sqrt(depth_sum_squares / count);
  const double predicted = std::sqrt(predicted_sum_squares / count);
  RecordProperty("noisy_rms_mm", std::to_string(measured));
  RecordProperty("noisy_depth_rms_mm", std::to_string(depth));
  RecordProperty("formula_mm", std::to_string(predicted));
  // 1,200 samples estimate an RMS to about 2 %: allow 5 % above the formula.
  EXPECT_LT(depth, 1.05 * predicted);
  EXPECT_GT(depth, 0.8 * predicted);  // the formula is the right size, not a loose bound
  EXPECT_LT(measured, 1.1 * predicted);  // lateral error adds little at 1 m
}

TEST(StereoTriangulation, BrightMarkersMatchedByTheEpipolarConstraint) {
  const StereoRig rig = syntheticRig();
  std::vector<Eigen::Vector3d> centres;
  for (int k = 0; k < 7; ++k) centres.emplace_back(-150.0 + 50.0 * k, 40.0 * std::sin(k), 950.0 + 15.0 * k);
  const RenderedPair pair = renderBlobs(rig, centres, 5.0, 2.0, 5);
  const auto observations = observeMarkers(pair.left, pair.right, rig, MarkerKind::kBlobs);
  ASSERT_EQ(observations.size(), centres.size());
  const auto found = triangulateMarkers(observations, rig);
  for (size_t k = 0; k < found.size(); ++k) EXPECT_LT((found[k].position_mm - centres[k]).norm(), 1.5) << k;
}

TEST(SyntheticStereo, TheMarkerGridsLabelsAreTheOnesTriangulationGivesAtTheirCentres) {
  const StereoRig rig = syntheticRig();
  EXPECT_NEAR(stereoBaseline_mm(rig), 120.0, 1e-9);
  const std::vector<SyntheticMarker> markers = syntheticMarkerGrid();
  ASSERT_EQ(markers.size(), 6u);
  EXPECT_LT((markerCentre(markers[0]) - markers[0].pose.translation()).norm(), 1e-9);  // the square's centre
  const std::vector<std::string> aruco = syntheticMarkerLabels(rig, markers, MarkerKind::kAruco);
  EXPECT_EQ(aruco[4], "aruco_4");
  std::vector<Eigen::Vector3d> centres;
  for (const SyntheticMarker& m : markers) centres.push_back(markerCentre(m));
  const std::vector<std::string> blobs = syntheticMarkerLabels(rig, markers, MarkerKind::kBlobs);
  // Triangulated, each blob_N lies at the centre given that label.
  const RenderedPair pair = renderBlobs(rig, centres, 5.0, 2.0, 7);
  const auto found = triangulateMarkers(observeMarkers(pair.left, pair.right, rig, MarkerKind::kBlobs), rig);
  ASSERT_EQ(found.size(), markers.size());
  for (const auto& f : found) {
    const size_t k = std::find(blobs.begin(), blobs.end(), f.label) - blobs.begin();
    ASSERT_LT(k, blobs.size()) << f.label;
    EXPECT_LT((f.position_mm - centres[k]).norm(), 1.5) << f.label;
  }
}

TEST(SyntheticStereo, RandomBoardPosesStayWithinTheirTiltsAndDepths) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Isometry3d p = randomBoardPose(rng);
    EXPECT_GE(p.translation().z(), 750.0);
    EXPECT_LE(p.translation().z(), 1150.0);
    EXPECT_GE(p.translation().x(), -240.0);
    EXPECT_LE(p.translation().x(), 0.0);
    // At most 0.45, 0.45 and 0.09 rad about the three axes: the board's normal within 0.64 rad of z.
    EXPECT_LT(std::acos((p.linear() * Eigen::Vector3d::UnitZ()).z()), 0.64);
  }
}

TEST(StereoCalibration, SyntheticCharucoBoards) {
  const StereoRig truth = syntheticRig();
  std::vector<cv::Mat> left, right;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> tilt(-0.4, 0.4), shift(-100, 100), depth(750, 1050);
  for (int i = 0; i < 6; ++i) {
    const RenderedPair pair = renderCharuco(truth, {7, 5}, 35.0,
                                            pose(tilt(rng), tilt(rng), 0.2 * tilt(rng), {shift(rng) - 120, 0.6 * shift(rng) - 90, depth(rng)}),
                                            2.0, 30 + i);
    left.push_back(pair.left);
    right.push_back(pair.right);
  }
  ChessboardSpec board{{7, 5}, 35.0};
  board.charuco = true;
  const StereoRig rig = calibrateStereo(left, right, board);
  EXPECT_GE(rig.pairs_used, 5);
  EXPECT_LE(rig.rms_px, 0.5);
  EXPECT_NEAR(cv::norm(rig.T), 120.0, 0.6);
  EXPECT_NEAR(rig.K_left.at<double>(0, 0), 1400.0, 0.005 * 1400.0);
}

// libpng once added its own stderr line for a damaged PNG ("bad adaptive filter value").
TEST(ImageFile, DamagedPngsAreToldBeforeDecoding) {
  std::vector<unsigned char> encoded;
  cv::imencode(".png", cv::Mat(40, 60, CV_8U, cv::Scalar(128)), encoded);
  const std::string png(encoded.begin(), encoded.end());
  EXPECT_EQ(pngDamage(png), "");
  EXPECT_EQ(pngDamage("not a png"), "");  // left to OpenCV
  EXPECT_EQ(pngDamage(png.substr(0, png.size() - 12)), "truncated (no IEND chunk)");
  EXPECT_NE(pngDamage(png.substr(0, png.size() / 2)).find("truncated (chunk at byte 33 is cut)"), std::string::npos)
      << pngDamage(png.substr(0, png.size() / 2));
  std::string flipped = png;
  flipped[45] ^= 0x55;  // inside the IDAT chunk that follows the 33-byte signature and IHDR
  EXPECT_EQ(pngDamage(flipped), "chunk IDAT at byte 33 fails its CRC");
}
