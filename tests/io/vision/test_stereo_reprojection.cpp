// The stereo triangulation's Ceres cost (io/vision/stereo_reprojection.h): its Jacobian
// (cv::projectPoints') against numeric derivatives with Ceres' GradientChecker, for markers 0.5
// to 1.5 m in front of the virtual stereo camera and of a calibrated-looking one (lens
// distortion, the right camera turned a degree), seen a fraction of a pixel from where they
// project.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "io/sim/synthetic_stereo.h"
#include "io/vision/stereo_reprojection.h"
#include "tests/ceres_gradient_check.h"

using namespace flexnav;

namespace {

StereoRig distortedRig() {
  StereoRig rig = syntheticRig();
  rig.D_left = (cv::Mat_<double>(1, 5) << -0.12, 0.08, 0.001, -0.0005, 0.0);
  rig.D_right = (cv::Mat_<double>(1, 5) << -0.11, 0.07, -0.0008, 0.0006, 0.0);
  cv::Mat turned;
  cv::Rodrigues(cv::Vec3d(0.01, -0.015, 0.005), turned);
  rig.R = turned;
  return rig;
}

// Where `p` projects through the rig (distortion included), `off_px` away.
std::pair<cv::Point2f, cv::Point2f> seen(const StereoRig& rig, const cv::Point3d& p, double off_px) {
  std::vector<cv::Point2d> left, right;
  cv::Mat rvec;
  cv::Rodrigues(rig.R, rvec);
  cv::projectPoints(std::vector<cv::Point3d>{p}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), rig.K_left, rig.D_left, left);
  cv::projectPoints(std::vector<cv::Point3d>{p}, rvec, rig.T, rig.K_right, rig.D_right, right);
  const cv::Point2d off(off_px, -0.6 * off_px);
  return {cv::Point2f(left[0] + off), cv::Point2f(right[0] - off)};
}

}  // namespace

TEST(StereoTriangulation, ReprojectionCostMatchesNumericDerivatives) {
  const std::vector<cv::Point3d> markers = {{60, 0, 1000}, {-150, 80, 800}, {200, -120, 1200}, {-40, -60, 500}, {300, 200, 1500},
                                            {0, 0, 700}};  // the last on the left camera's axis
  for (const auto& [what, rig] : {std::pair{"virtual stereo camera", syntheticRig()}, std::pair{"distorted, turned", distortedRig()}}) {
    for (const cv::Point3d& marker : markers) {
      for (double off_px : {0.0, 0.4}) {
        SCOPED_TRACE(std::string(what) + ", marker at z " + std::to_string(static_cast<int>(marker.z)) + " mm, " +
                     std::to_string(off_px) + " px off");
        const auto [left, right] = seen(rig, marker, off_px);
        const StereoReprojection cost(rig, left, right);
        double p[3] = {marker.x + 0.3, marker.y - 0.2, marker.z + 0.5};  // the linear triangulation's answer, not the refined one
        flexnav::testing::expectJacobiansMatchNumeric(cost, {p});
      }
    }
  }
}
