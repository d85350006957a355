#pragma once
// The stereo triangulation's Ceres cost (io/vision/stereo_triangulation.h): one 3D point (mm,
// left camera frame) projected into both images through OpenCV's camera model, against where it
// was seen; 4 residuals in pixels (left x, y, right x, y). Its Jacobian is cv::projectPoints' own
// (analytic, distortion included): central differences of it lose 1e-9 px/mm to round-off, a
// thousandth of the small cross terms the lens distortion adds.
#include <ceres/ceres.h>

#include "io/vision/stereo_rig.h"

namespace flexnav {

class StereoReprojection final : public ceres::SizedCostFunction<4, 3> {
 public:
  /// `rig` outlives the cost.
  StereoReprojection(const StereoRig& rig, const cv::Point2f& left, const cv::Point2f& right);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const StereoRig& rig_;
  cv::Mat right_rvec_;  // rig_.R as a rotation vector
  cv::Point2f left_, right_;
};

}  // namespace flexnav
