#pragma once
// A virtual stereo camera for tests and `flexnav simulate-stereo`: renders chessboards, ArUco
// markers and bright round markers with known 3D positions into two pinhole cameras (3x
// supersampled, Gaussian image noise), so detection, calibration and triangulation are checked
// against ground truth.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "io/vision/stereo_rig.h"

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

/// Bright discs of `radius_mm` at `centres_mm` (left frame), facing the cameras.
RenderedPair renderBlobs(const StereoRig& rig, const std::vector<Eigen::Vector3d>& centres_mm, double radius_mm,
                         double noise_grey, std::uint64_t seed);

/// Pinhole projection (no distortion) of a left-frame point into the left or right image.
cv::Point2d projectLeft(const StereoRig& rig, const Eigen::Vector3d& p);
cv::Point2d projectRight(const StereoRig& rig, const Eigen::Vector3d& p);

}  // namespace flexnav
