#pragma once
// A calibrated stereo camera pair (OpenCV's model: pinhole + Brown-Conrady distortion), the
// left camera's frame being the tracker frame, in mm. Read and written as docs/architecture.md's
// stereo.json: rms_px, image_size, K_left, D_left, K_right, D_right, R, T, pairs_used.
#include <string>

#include <opencv2/core.hpp>

namespace flexnav {

struct StereoRig {
  cv::Size image_size;
  cv::Mat K_left, D_left, K_right, D_right;  // 3x3 intrinsics, 1x5 distortion (CV_64F)
  cv::Mat R, T;                              // left camera frame to right camera frame (T in mm)
  double rms_px = 0.0;
  int pairs_used = 0;
};

/// The distance between the cameras' centres (mm): |T|.
double stereoBaseline_mm(const StereoRig& rig);

void writeStereoRig(const std::string& path, const StereoRig& rig);
/// Throws std::runtime_error "FILE: reason".
StereoRig readStereoRig(const std::string& path);

}  // namespace flexnav
