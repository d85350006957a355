#include "io/vision/stereo_calibration.h"

#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace flexnav {

std::vector<cv::Point2f> findChessboard(const cv::Mat& image, cv::Size inner_corners) {
  cv::Mat gray;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else gray = image;
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCornersSB(gray, inner_corners, corners, cv::CALIB_CB_ACCURACY)) corners.clear();
  return corners;
}

StereoRig calibrateStereo(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                          const ChessboardSpec& board) {
  if (left.size() != right.size()) throw std::invalid_argument("left and right image counts differ");
  std::vector<cv::Point3f> board_points;
  for (int r = 0; r < board.inner_corners.height; ++r)
    for (int c = 0; c < board.inner_corners.width; ++c)
      board_points.emplace_back(static_cast<float>(c * board.square_mm), static_cast<float>(r * board.square_mm), 0.0f);
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_left, image_right;
  StereoRig rig;
  for (size_t i = 0; i < left.size(); ++i) {
    if (left[i].empty() || right[i].empty()) throw std::invalid_argument("image pair " + std::to_string(i + 1) + " could not be read");
    if (rig.image_size.area() == 0) rig.image_size = left[i].size();
    if (left[i].size() != rig.image_size || right[i].size() != rig.image_size)
      throw std::invalid_argument("image pair " + std::to_string(i + 1) + " differs in size from the first");
    std::vector<cv::Point2f> l = findChessboard(left[i], board.inner_corners), r = findChessboard(right[i], board.inner_corners);
    if (l.empty() || r.empty()) continue;
    object.push_back(board_points);
    image_left.push_back(l);
    image_right.push_back(r);
  }
  rig.pairs_used = static_cast<int>(object.size());
  if (rig.pairs_used < 3)
    throw std::invalid_argument("the board was found in both images of only " + std::to_string(rig.pairs_used) +
                                " pairs (need 3): check --board (inner corners) and the images");
  std::vector<cv::Mat> rvecs, tvecs;
  cv::calibrateCamera(object, image_left, rig.image_size, rig.K_left, rig.D_left, rvecs, tvecs);
  cv::calibrateCamera(object, image_right, rig.image_size, rig.K_right, rig.D_right, rvecs, tvecs);
  cv::Mat essential, fundamental;
  rig.rms_px = cv::stereoCalibrate(object, image_left, image_right, rig.K_left, rig.D_left, rig.K_right, rig.D_right,
                                   rig.image_size, rig.R, rig.T, essential, fundamental, cv::CALIB_USE_INTRINSIC_GUESS);
  return rig;
}

}  // namespace flexnav
