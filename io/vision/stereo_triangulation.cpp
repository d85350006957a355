#include "io/vision/stereo_triangulation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <ceres/ceres.h>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "io/vision/stereo_reprojection.h"

namespace flexnav {

namespace {

cv::Mat gray(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat g;
  cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  return g;
}

std::map<int, std::vector<cv::Point2f>> detectAruco(const cv::Mat& image) {
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  parameters->cornerRefinementWinSize = 5;
  parameters->cornerRefinementMinAccuracy = 0.01;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray(image), dictionary, corners, ids, parameters);
  std::map<int, std::vector<cv::Point2f>> found;
  for (size_t i = 0; i < ids.size(); ++i) found[ids[i]] = corners[i];
  return found;
}

// Bright round blobs: threshold well above the background, then the intensity-weighted centroid
// of each connected region (sub-pixel, unlike the contour centre).
std::vector<cv::Point2f> detectBlobs(const cv::Mat& image) {
  const cv::Mat g = gray(image);
  double low = 0, high = 0;
  cv::minMaxLoc(g, &low, &high);
  cv::Mat mask;
  cv::threshold(g, mask, low + 0.5 * (high - low), 255, cv::THRESH_BINARY);
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids);
  std::vector<cv::Point2f> blobs;
  for (int k = 1; k < count; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    const double w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    if (area < 12 || w / h > 2.0 || h / w > 2.0) continue;  // specks and streaks are not markers
    double sum = 0, sx = 0, sy = 0;
    const int x0 = stats.at<int>(k, cv::CC_STAT_LEFT), y0 = stats.at<int>(k, cv::CC_STAT_TOP);
    for (int y = std::max(0, y0 - 2); y < std::min(g.rows, y0 + static_cast<int>(h) + 2); ++y)
      for (int x = std::max(0, x0 - 2); x < std::min(g.cols, x0 + static_cast<int>(w) + 2); ++x) {
        const double v = std::max(0.0, g.at<unsigned char>(y, x) - low);
        sum += v;
        sx += v * x;
        sy += v * y;
      }
    blobs.emplace_back(static_cast<float>(sx / sum), static_cast<float>(sy / sum));
  }
  std::sort(blobs.begin(), blobs.end(), [](const cv::Point2f& a, const cv::Point2f& b) { return a.x < b.x; });
  return blobs;
}

cv::Mat fundamentalMatrix(const StereoRig& rig) {
  const cv::Mat t = rig.T;
  const cv::Mat tx = (cv::Mat_<double>(3, 3) << 0, -t.at<double>(2), t.at<double>(1), t.at<double>(2), 0,
                      -t.at<double>(0), -t.at<double>(1), t.at<double>(0), 0);
  return rig.K_right.inv().t() * tx * rig.R * rig.K_left.inv();
}

std::vector<cv::Point2f> undistortToPixels(const std::vector<cv::Point2f>& points, const cv::Mat& k, const cv::Mat& d) {
  std::vector<cv::Point2f> out;
  if (!points.empty()) cv::undistortPoints(points, out, k, d, cv::noArray(), k);
  return out;
}

// Right blobs within 1.5 px of the epipolar line of left blob i, and not to its right.
std::vector<int> epipolarCandidates(const cv::Point2f& left, const std::vector<cv::Point2f>& right, const cv::Mat& f) {
  const cv::Mat line = f * (cv::Mat_<double>(3, 1) << left.x, left.y, 1.0);
  const double a = line.at<double>(0), b = line.at<double>(1), c = line.at<double>(2);
  std::vector<int> candidates;
  for (size_t j = 0; j < right.size(); ++j)
    if (std::abs(a * right[j].x + b * right[j].y + c) / std::hypot(a, b) < 1.5 && right[j].x < left.x + 1.0)
      candidates.push_back(static_cast<int>(j));
  return candidates;
}

// Blobs on one epipolar line keep their left-to-right order in both images (no occlusion), so
// a band with as many left as right blobs pairs up in order; a band that does not is skipped.
std::vector<MarkerObservation> matchBlobs(const std::vector<cv::Point2f>& left, const std::vector<cv::Point2f>& right,
                                          const StereoRig& rig) {
  const cv::Mat f = fundamentalMatrix(rig);
  const std::vector<cv::Point2f> ul = undistortToPixels(left, rig.K_left, rig.D_left);
  const std::vector<cv::Point2f> ur = undistortToPixels(right, rig.K_right, rig.D_right);
  std::vector<std::vector<int>> candidates;
  for (const auto& p : ul) candidates.push_back(epipolarCandidates(p, ur, f));
  std::vector<MarkerObservation> matched;
  for (size_t i = 0; i < ul.size(); ++i) {
    std::vector<size_t> band;  // left blobs (x order) that see the same right candidates
    for (size_t k = 0; k < ul.size(); ++k)
      if (candidates[k] == candidates[i]) band.push_back(k);
    if (candidates[i].empty() || band.size() != candidates[i].size()) continue;
    const size_t rank = static_cast<size_t>(std::find(band.begin(), band.end(), i) - band.begin());
    std::vector<int> in_order = candidates[i];
    std::sort(in_order.begin(), in_order.end(), [&](int a, int b) { return ur[a].x < ur[b].x; });
    matched.push_back({"blob_" + std::to_string(i), {left[i]}, {right[in_order[rank]]}});
  }
  return matched;
}

cv::Mat projection(const cv::Mat& k, const cv::Mat& r, const cv::Mat& t) {
  cv::Mat rt;
  cv::hconcat(r, t, rt);
  return k * rt;
}

}  // namespace

std::pair<Eigen::Vector3d, double> triangulatePoint(const cv::Point2f& left, const cv::Point2f& right, const StereoRig& rig) {
  const std::vector<cv::Point2f> l = undistortToPixels({left}, rig.K_left, rig.D_left);
  const std::vector<cv::Point2f> r = undistortToPixels({right}, rig.K_right, rig.D_right);
  cv::Mat homogeneous;
  cv::triangulatePoints(projection(rig.K_left, cv::Mat::eye(3, 3, CV_64F), cv::Mat::zeros(3, 1, CV_64F)),
                        projection(rig.K_right, rig.R, rig.T), l, r, homogeneous);
  homogeneous.convertTo(homogeneous, CV_64F);
  double p[3] = {homogeneous.at<double>(0) / homogeneous.at<double>(3), homogeneous.at<double>(1) / homogeneous.at<double>(3),
                 homogeneous.at<double>(2) / homogeneous.at<double>(3)};
  ceres::Problem problem;
  problem.AddResidualBlock(new StereoReprojection(rig, left, right), nullptr, p);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {{p[0], p[1], p[2]}, std::sqrt(2.0 * summary.final_cost / 4.0)};
}

std::vector<MarkerObservation> observeMarkers(const cv::Mat& left, const cv::Mat& right, const StereoRig& rig,
                                              MarkerKind kind) {
  if (left.empty() || right.empty()) throw std::invalid_argument("an image of the pair could not be read");
  if (left.size() != rig.image_size || right.size() != rig.image_size)
    throw std::invalid_argument("image size differs from the stereo calibration's");
  if (kind == MarkerKind::kBlobs) return matchBlobs(detectBlobs(left), detectBlobs(right), rig);
  const auto in_left = detectAruco(left), in_right = detectAruco(right);
  std::vector<MarkerObservation> matched;
  for (const auto& [id, corners] : in_left) {
    const auto other = in_right.find(id);
    if (other != in_right.end()) matched.push_back({"aruco_" + std::to_string(id), corners, other->second});
  }
  return matched;
}

std::vector<TriangulatedMarker> triangulateMarkers(const std::vector<MarkerObservation>& observations,
                                                   const StereoRig& rig) {
  std::vector<TriangulatedMarker> markers;
  for (const auto& o : observations) {
    TriangulatedMarker m{o.label, Eigen::Vector3d::Zero(), 0.0};
    double sum_squares = 0.0;
    for (size_t k = 0; k < o.left.size(); ++k) {
      const auto [point, rms] = triangulatePoint(o.left[k], o.right[k], rig);
      m.position_mm += point / static_cast<double>(o.left.size());
      sum_squares += rms * rms;
    }
    m.reprojection_rms_px = std::sqrt(sum_squares / o.left.size());
    markers.push_back(m);
  }
  return markers;
}

}  // namespace flexnav
