#pragma once
// A virtual stereo camera for tests and `flexnav simulate-stereo`: renders chessboards, ArUco
// markers and bright round markers with known 3D positions into two pinhole cameras (3x
// supersampled, Gaussian image noise), so detection, calibration and triangulation are checked
// against ground truth.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "io/vision/stereo_rig.h"
#include "io/vision/stereo_triangulation.h"

namespace flexnav {

/// 1280 x 960, f = 1400 px, principal point at the centre, no distortion, baseline 120 mm.
StereoRig syntheticRig();

struct RenderedPair {
  cv::Mat left, right;  // 8-bit grey
};

/// A chessboard (`inner` corners, `square_mm`) whose corner (0, 0) sits at `board_to_left`.
RenderedPair renderChessboard(const StereoRig& rig, cv::Size inner, double square_mm,
                              const Eigen::Isometry3d& board_to_left, double noise_grey, std::uint64_t seed);

/// A ChArUco board (`inner` corners + 1 squares each way, DICT_4X4_50, markers 0.7 of a
/// square), its chessboard corner 0 at `board_to_left` as OpenCV numbers them.
RenderedPair renderCharuco(const StereoRig& rig, cv::Size inner, double square_mm,
                           const Eigen::Isometry3d& board_to_left, double noise_grey, std::uint64_t seed);

struct SyntheticMarker {
  int id = 0;                      // ArUco DICT_4X4_50 id
  Eigen::Isometry3d pose;          // marker centre and orientation in the left camera frame (z toward the camera's back)
  double side_mm = 40.0;           // black square side (ArUco corners)
};

RenderedPair renderArucoMarkers(const StereoRig& rig, const std::vector<SyntheticMarker>& markers,
                                double noise_grey, std::uint64_t seed);
/// The 4 corners of a marker in the left frame, in ArUco's order (top-left, clockwise).
std::vector<Eigen::Vector3d> markerCorners(const SyntheticMarker& marker);
/// The centre of its square, where triangulation puts it (its corners' mean).
Eigen::Vector3d markerCentre(const SyntheticMarker& marker);

/// A board's pose as a hand holds one before the rig (board to left camera): tilted up to
/// 0.45 rad about x and y and 0.09 rad about z, 240 mm from side to side, 750 to 1150 mm away.
Eigen::Isometry3d randomBoardPose(std::mt19937_64& rng);
/// `simulate-stereo`'s six 40 mm markers (ids 0 to 5) in a 3 x 2 grid about 1 m away, tilted 0.3 rad.
std::vector<SyntheticMarker> syntheticMarkerGrid();
/// Their labels as triangulation gives them (io/vision/stereo_triangulation.h): aruco_ID, or,
/// bright markers having no id, blob_N by their place N from the left in the left image.
std::vector<std::string> syntheticMarkerLabels(const StereoRig& rig, const std::vector<SyntheticMarker>& markers,
                                               MarkerKind kind);

/// Bright discs of `radius_mm` at `centres_mm` (left frame), facing the cameras.
RenderedPair renderBlobs(const StereoRig& rig, const std::vector<Eigen::Vector3d>& centres_mm, double radius_mm,
                         double noise_grey, std::uint64_t seed);

/// Pinhole projection (no distortion) of a left-frame point into the left or right image.
cv::Point2d projectLeft(const StereoRig& rig, const Eigen::Vector3d& p);
cv::Point2d projectRight(const StereoRig& rig, const Eigen::Vector3d& p);

}  // namespace flexnav
