#include "io/sim/synthetic_stereo.h"

#include <algorithm>
#include <random>

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgproc.hpp>

namespace flexnav {

namespace {

constexpr int kSupersample = 3;
constexpr unsigned char kBackground = 110;

cv::Point2d project(const cv::Mat& k, const cv::Mat& r, const cv::Mat& t, const Eigen::Vector3d& p) {
  const cv::Mat x = r * (cv::Mat_<double>(3, 1) << p.x(), p.y(), p.z()) + t;
  const double u = x.at<double>(0) / x.at<double>(2), v = x.at<double>(1) / x.at<double>(2);
  return {k.at<double>(0, 0) * u + k.at<double>(0, 2), k.at<double>(1, 1) * v + k.at<double>(1, 2)};
}

// Warps `texture` onto the canvas so that its corners land on `image_corners` (supersampled px).
void paint(cv::Mat& canvas, const cv::Mat& texture, const std::vector<cv::Point2d>& image_corners) {
  const float w = static_cast<float>(texture.cols), h = static_cast<float>(texture.rows);
  const std::vector<cv::Point2f> from = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  std::vector<cv::Point2f> to;
  for (const auto& c : image_corners) to.emplace_back(static_cast<float>(c.x * kSupersample), static_cast<float>(c.y * kSupersample));
  cv::warpPerspective(texture, canvas, cv::getPerspectiveTransform(from, to), canvas.size(), cv::INTER_LINEAR,
                      cv::BORDER_TRANSPARENT);
}

cv::Mat finish(const cv::Mat& canvas, double noise_grey, std::mt19937_64& rng) {
  cv::Mat image;
  cv::resize(canvas, image, canvas.size() / kSupersample, 0, 0, cv::INTER_AREA);
  cv::Mat noisy(image.size(), CV_8U);
  std::normal_distribution<double> n(0.0, noise_grey);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      noisy.at<unsigned char>(y, x) = cv::saturate_cast<unsigned char>(image.at<unsigned char>(y, x) + n(rng));
  return noisy;
}

cv::Mat blankCanvas(const StereoRig& rig) {
  return cv::Mat(rig.image_size * kSupersample, CV_8U, cv::Scalar(kBackground));
}

cv::Mat identity() { return cv::Mat::eye(3, 3, CV_64F); }
cv::Mat zero() { return cv::Mat::zeros(3, 1, CV_64F); }

// Renders planar textures (each with its 3D corners: texture top-left, top-right, bottom-right,
// bottom-left) into both cameras.
RenderedPair renderQuads(const StereoRig& rig, const std::vector<std::pair<cv::Mat, std::vector<Eigen::Vector3d>>>& quads,
                         double noise_grey, std::uint64_t seed) {
  cv::Mat left = blankCanvas(rig), right = blankCanvas(rig);
  for (const auto& [texture, corners] : quads) {
    std::vector<cv::Point2d> in_left, in_right;
    for (const auto& c : corners) {
      in_left.push_back(projectLeft(rig, c));
      in_right.push_back(projectRight(rig, c));
    }
    paint(left, texture, in_left);
    paint(right, texture, in_right);
  }
  std::mt19937_64 rng(seed);
  return {finish(left, noise_grey, rng), finish(right, noise_grey, rng)};
}

}  // namespace

StereoRig syntheticRig() {
  StereoRig rig;
  rig.image_size = {1280, 960};
  rig.K_left = (cv::Mat_<double>(3, 3) << 1400, 0, 640, 0, 1400, 480, 0, 0, 1);
  rig.K_right = rig.K_left.clone();
  rig.D_left = cv::Mat::zeros(1, 5, CV_64F);
  rig.D_right = cv::Mat::zeros(1, 5, CV_64F);
  rig.R = identity();
  rig.T = (cv::Mat_<double>(3, 1) << -120.0, 0.0, 0.0);  // the right camera sits 120 mm to the left camera's right
  return rig;
}

cv::Point2d projectLeft(const StereoRig& rig, const Eigen::Vector3d& p) { return project(rig.K_left, identity(), zero(), p); }
cv::Point2d projectRight(const StereoRig& rig, const Eigen::Vector3d& p) { return project(rig.K_right, rig.R, rig.T, p); }

RenderedPair renderChessboard(const StereoRig& rig, cv::Size inner, double square_mm,
                              const Eigen::Isometry3d& board_to_left, double noise_grey, std::uint64_t seed) {
  constexpr int kSquarePx = 60;
  // One white square of margin all round, then (inner + 1) squares each way.
  const int cols = inner.width + 3, rows = inner.height + 3;
  cv::Mat texture(rows * kSquarePx, cols * kSquarePx, CV_8U, cv::Scalar(235));
  for (int r = 1; r < rows - 1; ++r)
    for (int c = 1; c < cols - 1; ++c)
      if ((r + c) % 2 == 0) texture(cv::Rect(c * kSquarePx, r * kSquarePx, kSquarePx, kSquarePx)).setTo(20);
  // Inner corner (0, 0) is at texture square corner (2, 2).
  const auto at = [&](double c, double r) { return board_to_left * Eigen::Vector3d((c - 2) * square_mm, (r - 2) * square_mm, 0); };
  return renderQuads(rig, {{texture, {at(0, 0), at(cols, 0), at(cols, rows), at(0, rows)}}}, noise_grey, seed);
}

RenderedPair renderCharuco(const StereoRig& rig, cv::Size inner, double square_mm,
                           const Eigen::Isometry3d& board_to_left, double noise_grey, std::uint64_t seed) {
  constexpr int kSquarePx = 80, kMarginPx = 80;
  const int cols = inner.width + 1, rows = inner.height + 1;
  const cv::Ptr<cv::aruco::CharucoBoard> board = cv::aruco::CharucoBoard::create(
      cols, rows, 1.0f, 0.7f, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50));
  cv::Mat drawn;
  board->draw({cols * kSquarePx + 2 * kMarginPx, rows * kSquarePx + 2 * kMarginPx}, drawn, kMarginPx, 1);
  cv::Mat texture = drawn.clone();
  texture.setTo(20, drawn < 128);
  texture.setTo(235, drawn >= 128);
  // OpenCV's board frame: square (0, 0) at the origin; the drawing adds the margin.
  const double margin = static_cast<double>(kMarginPx) / kSquarePx;
  const auto at = [&](double c, double r) { return board_to_left * Eigen::Vector3d((c - margin) * square_mm, (r - margin) * square_mm, 0); };
  const double w = cols + 2 * margin, h = rows + 2 * margin;
  return renderQuads(rig, {{texture, {at(0, 0), at(w, 0), at(w, h), at(0, h)}}}, noise_grey, seed);
}

std::vector<Eigen::Vector3d> markerCorners(const SyntheticMarker& m) {
  const double h = 0.5 * m.side_mm;
  return {m.pose * Eigen::Vector3d(-h, -h, 0), m.pose * Eigen::Vector3d(h, -h, 0), m.pose * Eigen::Vector3d(h, h, 0),
          m.pose * Eigen::Vector3d(-h, h, 0)};
}

RenderedPair renderArucoMarkers(const StereoRig& rig, const std::vector<SyntheticMarker>& markers, double noise_grey,
                                std::uint64_t seed) {
  constexpr int kMarkerPx = 240, kQuietPx = 60;  // a white quiet zone of a quarter side around each marker
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  std::vector<std::pair<cv::Mat, std::vector<Eigen::Vector3d>>> quads;
  for (const auto& m : markers) {
    cv::Mat marker;
    cv::aruco::drawMarker(dictionary, m.id, kMarkerPx, marker, 1);
    cv::Mat texture(kMarkerPx + 2 * kQuietPx, kMarkerPx + 2 * kQuietPx, CV_8U, cv::Scalar(235));
    cv::Mat inked = marker.clone();
    inked.setTo(20, marker < 128);
    inked.setTo(235, marker >= 128);
    inked.copyTo(texture(cv::Rect(kQuietPx, kQuietPx, kMarkerPx, kMarkerPx)));
    const double h = 0.5 * m.side_mm * (kMarkerPx + 2.0 * kQuietPx) / kMarkerPx;
    quads.push_back({texture, {m.pose * Eigen::Vector3d(-h, -h, 0), m.pose * Eigen::Vector3d(h, -h, 0),
                               m.pose * Eigen::Vector3d(h, h, 0), m.pose * Eigen::Vector3d(-h, h, 0)}});
  }
  return renderQuads(rig, quads, noise_grey, seed);
}

RenderedPair renderBlobs(const StereoRig& rig, const std::vector<Eigen::Vector3d>& centres_mm, double radius_mm,
                         double noise_grey, std::uint64_t seed) {
  constexpr int kDiscPx = 200;
  cv::Mat texture(kDiscPx, kDiscPx, CV_8U, cv::Scalar(kBackground));
  cv::circle(texture, {kDiscPx / 2, kDiscPx / 2}, kDiscPx / 2 - 2, cv::Scalar(250), cv::FILLED, cv::LINE_AA);
  std::vector<std::pair<cv::Mat, std::vector<Eigen::Vector3d>>> quads;
  for (const auto& c : centres_mm) {
    const double r = radius_mm * kDiscPx / (kDiscPx - 4.0);
    quads.push_back({texture, {c + Eigen::Vector3d(-r, -r, 0), c + Eigen::Vector3d(r, -r, 0), c + Eigen::Vector3d(r, r, 0),
                               c + Eigen::Vector3d(-r, r, 0)}});
  }
  return renderQuads(rig, quads, noise_grey, seed);
}

Eigen::Vector3d markerCentre(const SyntheticMarker& marker) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : markerCorners(marker)) c += p / 4.0;
  return c;
}

Eigen::Isometry3d randomBoardPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> tilt(-0.45, 0.45), shift(-120, 120), depth(750, 1150);
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = (Eigen::AngleAxisd(0.2 * tilt(rng), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX())).toRotationMatrix();
  p.translation() << shift(rng) - 120, 0.6 * shift(rng) - 75, depth(rng);
  return p;
}

std::vector<SyntheticMarker> syntheticMarkerGrid() {
  std::vector<SyntheticMarker> markers;
  for (int k = 0; k < 6; ++k) {
    SyntheticMarker m{k, Eigen::Isometry3d::Identity(), 40.0};
    m.pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, -0.7, 0).normalized()).toRotationMatrix();
    m.pose.translation() << (k % 3 - 1) * 110.0 + 60, (k / 3 - 0.5) * 120.0, 1000.0 + 20.0 * k;
    markers.push_back(m);
  }
  return markers;
}

std::vector<std::string> syntheticMarkerLabels(const StereoRig& rig, const std::vector<SyntheticMarker>& markers,
                                               MarkerKind kind) {
  std::vector<std::string> labels(markers.size());
  if (kind == MarkerKind::kAruco) {
    for (size_t k = 0; k < markers.size(); ++k) labels[k] = "aruco_" + std::to_string(markers[k].id);
    return labels;
  }
  std::vector<int> order(markers.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return projectLeft(rig, markerCentre(markers[a])).x < projectLeft(rig, markerCentre(markers[b])).x;
  });
  for (size_t rank = 0; rank < order.size(); ++rank) labels[order[rank]] = "blob_" + std::to_string(rank);
  return labels;
}

}  // namespace flexnav
