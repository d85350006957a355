#include "io/vision/stereo_calibration.h"

#include <map>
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

cv::Ptr<cv::aruco::CharucoBoard> charucoBoard(const ChessboardSpec& board) {
  const double marker = board.marker_mm > 0.0 ? board.marker_mm : 0.7 * board.square_mm;
  return cv::aruco::CharucoBoard::create(board.inner_corners.width + 1, board.inner_corners.height + 1,
                                         static_cast<float>(board.square_mm), static_cast<float>(marker),
                                         cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50));
}

namespace {

// ChArUco corners seen in both images of a pair (a partly hidden board still counts).
bool matchCharuco(const cv::Mat& left, const cv::Mat& right, const cv::Ptr<cv::aruco::CharucoBoard>& board,
                  std::vector<cv::Point3f>& object, std::vector<cv::Point2f>& in_left, std::vector<cv::Point2f>& in_right) {
  std::map<int, cv::Point2f> corners[2];
  const cv::Mat* images[2] = {&left, &right};
  for (int side = 0; side < 2; ++side) {
    std::vector<std::vector<cv::Point2f>> marker_corners;
    std::vector<int> marker_ids, ids;
    std::vector<cv::Point2f> found;
    cv::aruco::detectMarkers(*images[side], board->dictionary, marker_corners, marker_ids);
    if (marker_ids.empty()) return false;
    cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, *images[side], board, found, ids);
    for (size_t k = 0; k < ids.size(); ++k) corners[side][ids[k]] = found[k];
  }
  for (const auto& [id, point] : corners[0]) {
    const auto other = corners[1].find(id);
    if (other == corners[1].end()) continue;
    object.push_back(board->chessboardCorners[id]);
    in_left.push_back(point);
    in_right.push_back(other->second);
  }
  return object.size() >= 6;
}

}  // namespace

StereoRig calibrateStereo(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                          const ChessboardSpec& board) {
  if (left.size() != right.size()) throw std::invalid_argument("left and right image counts differ");
  std::vector<cv::Point3f> board_points;
  for (int r = 0; r < board.inner_corners.height; ++r)
    for (int c = 0; c < board.inner_corners.width; ++c)
      board_points.emplace_back(static_cast<float>(c * board.square_mm), static_cast<float>(r * board.square_mm), 0.0f);
  const cv::Ptr<cv::aruco::CharucoBoard> charuco = board.charuco ? charucoBoard(board) : nullptr;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_left, image_right;
  StereoRig rig;
  for (size_t i = 0; i < left.size(); ++i) {
    if (left[i].empty() || right[i].empty()) throw std::invalid_argument("image pair " + std::to_string(i + 1) + " could not be read");
    if (rig.image_size.area() == 0) rig.image_size = left[i].size();
    if (left[i].size() != rig.image_size || right[i].size() != rig.image_size)
      throw std::invalid_argument("image pair " + std::to_string(i + 1) + " differs in size from the first");
    if (board.charuco) {
      std::vector<cv::Point3f> o;
      std::vector<cv::Point2f> l, r;
      if (!matchCharuco(left[i], right[i], charuco, o, l, r)) continue;
      object.push_back(o);
      image_left.push_back(l);
      image_right.push_back(r);
      continue;
    }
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
