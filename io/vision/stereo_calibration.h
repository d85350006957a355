#pragma once
// Stereo calibration from chessboard image pairs (OpenCV: findChessboardCornersSB, then
// calibrateCamera per camera and stereoCalibrate for the pair).
#include <string>
#include <vector>

#include "io/vision/stereo_rig.h"

namespace flexnav {

struct ChessboardSpec {
  cv::Size inner_corners;  // columns x rows of inner corners
  double square_mm = 0.0;
};

/// Pairs where the board is not found in both images are skipped (counted out of pairs_used).
/// Throws std::invalid_argument with the reason: unreadable images, different sizes, fewer
/// than 3 usable pairs.
StereoRig calibrateStereo(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                          const ChessboardSpec& board);

/// Chessboard corners with sub-pixel accuracy, or empty when the board is not found.
std::vector<cv::Point2f> findChessboard(const cv::Mat& image, cv::Size inner_corners);

}  // namespace flexnav
