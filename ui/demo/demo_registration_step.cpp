#include "ui/demo/demo_registration_step.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "core/common/units.h"
#include "io/devices/digitizer.h"
#include "io/files/atomic_file.h"
#include "io/files/fiducials.h"
#include "io/files/text_format.h"
#include "io/files/transform_json.h"
#include "io/files/triangle_mesh.h"
#include "io/transport/line_source.h"
#include "io/transport/pseudo_terminal.h"
#include "io/vision/stereo_triangulation.h"
#include "io/sim/synthetic_stereo.h"

namespace flexnav {

namespace {

constexpr double kMarkerSide_mm = 80.0;      // ArUco markers on the cradle, seen from 2 m
constexpr double kStylusFle_mm = 0.3;        // the tracked stylus, per axis (1 sigma)
constexpr double kDigitizerTimeout_s = 5.0;

// The left camera 2 m from the cradle's middle, looking at the cradle's plane 20 deg off its
// normal, the image's x along the cradle (OpenCV's camera axes: x right, y down, z forward).
Eigen::Isometry3d cameraToModel(const InstrumentConfig& instrument, const Eigen::Isometry3d& base_to_model) {
  const Eigen::Vector3d middle = base_to_model * Eigen::Vector3d(0.5 * instrument.length_mm, 0.0, 0.0);
  const Eigen::Matrix3d cradle = base_to_model.linear();
  const Eigen::Vector3d x = cradle.col(0);
  const Eigen::Vector3d z = Eigen::AngleAxisd(20.0 * kDegToRad, x) * -cradle.col(2);
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear() << x, z.cross(x), z;
  camera.translation() = middle - 2000.0 * z;
  return camera;
}

// Six markers in pairs along the cradle, 70 mm either side of the shaft (instrument frame).
FiducialSet cradleFiducials(const InstrumentConfig& instrument) {
  FiducialSet set;
  int id = 0;
  for (double along : {0.06, 0.5, 0.94})
    for (double across : {-70.0, 70.0}) {
      set.labels.push_back("aruco_" + std::to_string(id++));
      set.points_mm.emplace_back(along * instrument.length_mm, across, 0.0);
    }
  return set;
}

// The fiducials of `all` that `seen` has too (a marker hidden or not found is left out).
FiducialSet withLabelsOf(const FiducialSet& all, const FiducialSet& seen) {
  FiducialSet kept;
  for (size_t k = 0; k < all.labels.size(); ++k)
    if (std::find(seen.labels.begin(), seen.labels.end(), all.labels[k]) != seen.labels.end()) {
      kept.labels.push_back(all.labels[k]);
      kept.points_mm.push_back(all.points_mm[k]);
    }
  return kept;
}

FiducialSet transformed(const FiducialSet& set, const Eigen::Isometry3d& t) {
  FiducialSet out = set;
  for (Eigen::Vector3d& p : out.points_mm) p = t * p;
  return out;
}

std::string writeImage(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  writeFileAtomically(path.string(), std::string(bytes.begin(), bytes.end()));
  return path.string();
}

// The cradle's markers rendered into the stereo pair, found and triangulated (left camera frame).
FiducialSet seenByStereo(const FiducialSet& in_tracker, std::uint64_t seed, const std::filesystem::path& dir,
                         std::vector<std::string>& files) {
  const StereoRig rig = syntheticRig();
  std::vector<SyntheticMarker> markers;
  for (size_t k = 0; k < in_tracker.points_mm.size(); ++k) {
    SyntheticMarker m{static_cast<int>(k), Eigen::Isometry3d::Identity(), kMarkerSide_mm};
    m.pose.linear() = Eigen::AngleAxisd(0.35, Eigen::Vector3d(1.0, -0.6, 0.0).normalized()).toRotationMatrix();
    m.pose.translation() = in_tracker.points_mm[k];
    markers.push_back(m);
  }
  const RenderedPair pair = renderArucoMarkers(rig, markers, 2.0, seed);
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

// Six points of the body surface spread over its front and flanks: the mesh's vertices farthest
// out from its centre along six directions.
FiducialSet skinFiducials(const std::string& body_mesh) {
  const TriangleMesh mesh = readTriangleMesh(body_mesh);
  const Eigen::Vector3d centre = 0.5 * (mesh.boundsMin() + mesh.boundsMax()).cast<double>();
  FiducialSet set;
  const std::vector<Eigen::Vector3d> directions = {{1, 0, 0.5}, {-1, 0, 0.5}, {0, -1, 0.8}, {0, -1, -0.8}, {0.7, -1, 0}, {-0.7, -1, 0}};
  for (size_t k = 0; k < directions.size(); ++k) {
    const Eigen::Vector3d d = directions[k].normalized();
    const auto far = std::max_element(mesh.points.begin(), mesh.points.end(), [&](const auto& a, const auto& b) {
      return (a.template cast<double>() - centre).dot(d) < (b.template cast<double>() - centre).dot(d);
    });
    set.labels.push_back("skin_" + std::to_string(k + 1));
    set.points_mm.push_back(far->cast<double>());
  }
  return set;
}

// The stylus touching each skin fiducial, as the digitizer sends it: a line per point over a pty.
FiducialSet touchedWithStylus(const FiducialSet& in_tracker, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> fle(0.0, kStylusFle_mm);
  std::string lines;
  for (size_t k = 0; k < in_tracker.points_mm.size(); ++k) {
    const Eigen::Vector3d p = in_tracker.points_mm[k] + Eigen::Vector3d(fle(rng), fle(rng), fle(rng));
    lines += formatted("%s,%.3f,%.3f,%.3f\n", in_tracker.labels[k].c_str(), p.x(), p.y(), p.z());
  }
  PseudoTerminal digitizer;
  std::thread stylus([&] {
    if (!digitizer.waitForReader(kDigitizerTimeout_s)) return;
    digitizer.write(reinterpret_cast<const std::uint8_t*>(lines.data()), lines.size(), 1.0);
    digitizer.drain(1.0);
    digitizer.hangUp();
  });
  DigitizedPoints got;
  try {
    const auto source = LineSource::open(digitizer.devicePath());
    got = readDigitizer(*source, static_cast<int>(in_tracker.points_mm.size()), kDigitizerTimeout_s);
  } catch (...) {
    stylus.join();
    throw;
  }
  stylus.join();
  return got.points;
}

// The FLE from the FRE (Fitzpatrick: E[FRE^2] = (1 - 2/N) FLE^2), as a user without the truth has it.
double fleFromFre(const RegistrationResult& r) {
  const double n = static_cast<double>(r.residuals_mm.size());
  return r.fre_rms_mm * std::sqrt(n / std::max(1.0, n - 2.0));
}

RegistrationFigures figuresAt(const RegistrationResult& r, const MatchedFiducials& m, const Eigen::Isometry3d& truth,
                              const std::vector<Eigen::Vector3d>& targets, const std::string& what) {
  RegistrationFigures f;
  f.fiducials = static_cast<int>(m.moving.size());
  f.fre_rms_mm = r.fre_rms_mm;
  f.targets = what;
  double predicted = 0.0, error = 0.0;
  for (const Eigen::Vector3d& p : targets) {
    predicted += std::pow(predictedTre_mm(m.moving, p, fleFromFre(r)), 2);
    const double e = (applyTransform(r.moving_to_fixed, p) - truth * p).norm();
    error += e * e;
    f.true_tre_max_mm = std::max(f.true_tre_max_mm, e);
  }
  f.predicted_tre_rms_mm = std::sqrt(predicted / targets.size());
  f.true_tre_rms_mm = std::sqrt(error / targets.size());
  return f;
}

RegistrationResult registered(const MatchedFiducials& m, const std::string& what) {
  if (m.moving.size() < 4) throw std::runtime_error(what + ": only " + std::to_string(m.moving.size()) + " fiducials found");
  return registerFiducials(m.moving, m.fixed, RegistrationMode::kRigid, m.labels);
}

std::vector<Eigen::Vector3d> cradleSensors(const InstrumentConfig& instrument) {
  std::vector<Eigen::Vector3d> points;
  for (double arc : instrument.sensorArcs_mm()) points.emplace_back(arc, 0.0, 0.0);
  return points;
}

std::vector<Eigen::Vector3d> everyTenth(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> picked;
  for (size_t i = 0; i < points.size(); i += 10) picked.push_back(points[i]);
  return picked;
}

std::string saved(const std::filesystem::path& path, const FiducialSet& set) {
  writeFiducials(path.string(), set);
  return path.string();
}

}  // namespace

DemoRegistration registerThroughTracker(const InstrumentConfig& instrument, const Eigen::Isometry3d& base_to_model,
                                        const std::string& body_mesh, const std::vector<Eigen::Vector3d>& plan,
                                        std::uint64_t seed, const std::filesystem::path& out) {
  DemoRegistration r;
  std::filesystem::create_directories(out);
  r.true_model_to_tracker = cameraToModel(instrument, base_to_model).inverse();
  const Eigen::Isometry3d true_instrument_to_tracker = r.true_model_to_tracker * base_to_model;

  const FiducialSet cradle = cradleFiducials(instrument);
  const FiducialSet seen = seenByStereo(transformed(cradle, true_instrument_to_tracker), seed, out, r.files);
  const MatchedFiducials cradle_pairs = matchByLabel(withLabelsOf(cradle, seen), seen);
  const RegistrationResult to_tracker = registered(cradle_pairs, "the cradle's markers in the stereo images");
  r.cradle = figuresAt(to_tracker, cradle_pairs, true_instrument_to_tracker, cradleSensors(instrument), "the sensors in the cradle");

  const FiducialSet skin = skinFiducials(body_mesh);
  const FiducialSet touched = touchedWithStylus(transformed(skin, r.true_model_to_tracker), seed + 1);
  const MatchedFiducials skin_pairs = matchByLabel(skin, touched);
  const RegistrationResult model = registered(skin_pairs, "the skin fiducials from the digitizer");
  const std::vector<Eigen::Vector3d> colon = everyTenth(plan);
  r.skin = figuresAt(model, skin_pairs, r.true_model_to_tracker, colon, "the colon midline, every 10th point");

  r.transforms.set({"InstrumentToTracker", to_tracker.moving_to_fixed});
  r.transforms.set({"ModelToTracker", model.moving_to_fixed});
  const Eigen::Matrix4d instrument_to_model = r.transforms.get("InstrumentToModel").matrix;
  double error = 0.0, predicted = 0.0;
  for (const Eigen::Vector3d& p : cradleSensors(instrument)) {
    const double e = (applyTransform(instrument_to_model, p) - base_to_model * p).norm();
    error += e * e;
    r.instrument_in_model.true_tre_max_mm = std::max(r.instrument_in_model.true_tre_max_mm, e);
    predicted += std::pow(predictedTre_mm(cradle_pairs.moving, p, fleFromFre(to_tracker)), 2) +
                 std::pow(predictedTre_mm(skin_pairs.moving, base_to_model * p, fleFromFre(model)), 2);
  }
  const double n = static_cast<double>(instrument.sensors.size());
  r.instrument_in_model = {0, 0.0, std::sqrt(predicted / n), std::sqrt(error / n), r.instrument_in_model.true_tre_max_mm,
                           "the sensors in the cradle, in the model (both registrations composed)"};

  r.files.push_back(saved(out / "cradle_fiducials_instrument.csv", cradle));
  r.files.push_back(saved(out / "cradle_fiducials_tracker.csv", seen));
  r.files.push_back(saved(out / "skin_fiducials_model.csv", skin));
  r.files.push_back(saved(out / "skin_fiducials_tracker.csv", touched));
  for (const std::string name : {"InstrumentToTracker", "ModelToTracker", "TrackerToModel", "InstrumentToModel"}) {
    const std::string path = (out / (name + ".json")).string();
    writeTransformJson(path, r.transforms.get(name));
    r.files.push_back(path);
  }
  return r;
}

}  // namespace flexnav
