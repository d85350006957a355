#pragma once
// Fiducials seen by a calibrated stereo pair, as labelled 3D points in mm in the left camera
// frame: ArUco markers (corners refined to sub-pixel, matched by id) or bright circular markers
// (intensity-weighted centroids, matched by the epipolar constraint); undistorted, triangulated
// linearly, then refined by least squares on the reprojection error in both images (Ceres).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/vision/stereo_rig.h"

namespace flexnav {

enum class MarkerKind { kAruco, kBlobs };

struct TriangulatedMarker {
  std::string label;                  // "aruco_<id>", or "blob_<n>": n-th from the left in the left image
                                      // (unlabelled markers: rename before registering)
  Eigen::Vector3d position_mm;        // left camera frame
  double reprojection_rms_px = 0.0;   // both images, after refinement
};

struct MarkerObservation {
  std::string label;
  std::vector<cv::Point2f> left, right;  // 4 corners (ArUco) or 1 centre (blob), matched
};

/// Detects and matches markers in a rectified-or-not image pair.
std::vector<MarkerObservation> observeMarkers(const cv::Mat& left, const cv::Mat& right, const StereoRig& rig,
                                              MarkerKind kind);

/// Triangulates matched observations (a marker's position: the mean of its corners).
std::vector<TriangulatedMarker> triangulateMarkers(const std::vector<MarkerObservation>& observations,
                                                   const StereoRig& rig);

/// One point from a matched pixel pair: linear triangulation of undistorted points, refined on
/// the reprojection error. Returns the point and its RMS reprojection error (px).
std::pair<Eigen::Vector3d, double> triangulatePoint(const cv::Point2f& left, const cv::Point2f& right,
                                                    const StereoRig& rig);

}  // namespace flexnav
