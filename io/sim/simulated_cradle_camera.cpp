#include "io/sim/simulated_cradle_camera.h"

#include <opencv2/imgcodecs.hpp>

#include "core/common/units.h"
#include "io/files/atomic_file.h"
#include "io/sim/synthetic_stereo.h"
#include "io/vision/stereo_triangulation.h"

namespace flexnav {

namespace {

constexpr double kMarkerSide_mm = 80.0;  // seen from 2 m
constexpr double kDistance_mm = 2000.0;
constexpr double kOffNormal_deg = 20.0;
constexpr double kImageNoise_grey = 2.0;

std::string writeImage(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  writeFileAtomically(path.string(), std::string(bytes.begin(), bytes.end()));
  return path.string();
}

// Each marker at its point, tilted a little toward the cameras' baseline as a cradle's would be.
std::vector<SyntheticMarker> markersAt(const FiducialSet& in_camera) {
  std::vector<SyntheticMarker> markers;
  for (size_t k = 0; k < in_camera.points_mm.size(); ++k) {
    SyntheticMarker m{static_cast<int>(k), Eigen::Isometry3d::Identity(), kMarkerSide_mm};
    m.pose.linear() = Eigen::AngleAxisd(0.35, Eigen::Vector3d(1.0, -0.6, 0.0).normalized()).toRotationMatrix();
    m.pose.translation() = in_camera.points_mm[k];
    markers.push_back(m);
  }
  return markers;
}

}  // namespace

Eigen::Isometry3d cradleCameraToModel(const InstrumentConfig& instrument, const Eigen::Isometry3d& instrument_to_model) {
  const Eigen::Vector3d middle = instrument_to_model * Eigen::Vector3d(0.5 * instrument.length_mm, 0.0, 0.0);
  const Eigen::Matrix3d cradle = instrument_to_model.linear();
  const Eigen::Vector3d x = cradle.col(0);
  const Eigen::Vector3d z = Eigen::AngleAxisd(kOffNormal_deg * kDegToRad, x) * -cradle.col(2);
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear() << x, z.cross(x), z;
  camera.translation() = middle - kDistance_mm * z;
  return camera;
}

FiducialSet cradleMarkers(const InstrumentConfig& instrument) {
  FiducialSet set;
  int id = 0;
  for (double along : {0.06, 0.5, 0.94})
    for (double across : {-70.0, 70.0}) {
      set.labels.push_back("aruco_" + std::to_string(id++));
      set.points_mm.emplace_back(along * instrument.length_mm, across, 0.0);
    }
  return set;
}

FiducialSet seenByStereo(const FiducialSet& in_camera, std::uint64_t seed, const std::filesystem::path& dir,
                         std::vector<std::string>& files) {
  const StereoRig rig = syntheticRig();
  const RenderedPair pair = renderArucoMarkers(rig, markersAt(in_camera), kImageNoise_grey, seed);
  files.push_back(writeImage(dir / "stereo_left.png", pair.left));
  files.push_back(writeImage(dir / "stereo_right.png", pair.right));
  writeStereoRig((dir / "stereo.json").string(), rig);
  files.push_back((dir / "stereo.json").string());
  FiducialSet seen;
  for (const TriangulatedMarker& m : triangulateMarkers(observeMarkers(pair.left, pair.right, rig, MarkerKind::kAruco), rig)) {
    seen.labels.push_back(m.label);
    seen.points_mm.push_back(m.position_mm);
  }
  return seen;
}

}  // namespace flexnav
