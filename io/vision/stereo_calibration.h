#pragma once
// Stereo calibration from chessboard image pairs (OpenCV: findChessboardCornersSB, then
// calibrateCamera per camera and stereoCalibrate for the pair).
#include <string>
#include <vector>

#include <opencv2/aruco/charuco.hpp>

#include "io/vision/stereo_rig.h"

namespace flexnav {

struct ChessboardSpec {
  cv::Size inner_corners;  // columns x rows of inner corners
  double square_mm = 0.0;
  bool charuco = false;    // a ChArUco board (DICT_4X4_50 markers in the white squares)
  double marker_mm = 0.0;  // ChArUco marker side; default 0.7 of the square
};

/// Pairs where the board is not found in both images are skipped (counted out of pairs_used).
/// Throws std::invalid_argument with the reason: unreadable images, different sizes, fewer
/// than 3 usable pairs.
StereoRig calibrateStereo(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                          const ChessboardSpec& board);

/// Chessboard corners with sub-pixel accuracy, or empty when the board is not found.
std::vector<cv::Point2f> findChessboard(const cv::Mat& image, cv::Size inner_corners);

/// The ChArUco board of a spec (squares = inner corners + 1 each way).
cv::Ptr<cv::aruco::CharucoBoard> charucoBoard(const ChessboardSpec& board);

}  // namespace flexnav
