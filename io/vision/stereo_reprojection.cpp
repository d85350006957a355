#include "io/vision/stereo_reprojection.h"

#include <vector>

#include <opencv2/calib3d.hpp>

namespace flexnav {

namespace {

// One camera's two residuals (projected - seen) and, where `jacobian_rows` is given, their
// derivatives by the left-frame point (2 rows of 3): projectPoints' by the translation (the
// point in the camera frame), turned by the left-to-camera rotation.
void reproject(const cv::Point3d& point, const cv::Mat& rvec, const cv::Mat& tvec, const cv::Mat& k, const cv::Mat& d,
               const cv::Mat& rotation, const cv::Point2f& seen, double* residual, double* jacobian_rows) {
  std::vector<cv::Point2d> image;
  cv::Mat jacobian;
  if (jacobian_rows)
    cv::projectPoints(std::vector<cv::Point3d>{point}, rvec, tvec, k, d, image, jacobian);
  else
    cv::projectPoints(std::vector<cv::Point3d>{point}, rvec, tvec, k, d, image);
  residual[0] = image[0].x - seen.x;
  residual[1] = image[0].y - seen.y;
  if (!jacobian_rows) return;
  const cv::Mat by_point = jacobian(cv::Rect(3, 0, 3, 2)) * rotation;  // columns 3..5: d/d tvec
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) jacobian_rows[3 * r + c] = by_point.at<double>(r, c);
}

}  // namespace

StereoReprojection::StereoReprojection(const StereoRig& rig, const cv::Point2f& left, const cv::Point2f& right)
    : rig_(rig), left_(left), right_(right) {
  cv::Rodrigues(rig.R, right_rvec_);
}

bool StereoReprojection::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const cv::Point3d point(parameters[0][0], parameters[0][1], parameters[0][2]);
  double* jacobian = jacobians ? jacobians[0] : nullptr;
  const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F), identity = cv::Mat::eye(3, 3, CV_64F);
  reproject(point, zero, zero, rig_.K_left, rig_.D_left, identity, left_, residuals, jacobian);
  reproject(point, right_rvec_, rig_.T, rig_.K_right, rig_.D_right, rig_.R, right_, residuals + 2,
            jacobian ? jacobian + 6 : nullptr);
  return true;
}

}  // namespace flexnav
