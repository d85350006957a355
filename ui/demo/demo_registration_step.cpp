#include "ui/demo/demo_registration_step.h"

#include <stdexcept>

#include "core/geometry/extreme_points.h"
#include "core/geometry/polyline.h"
#include "io/files/fiducials.h"
#include "io/files/transform_json.h"
#include "io/files/triangle_mesh.h"
#include "io/sim/simulated_cradle_camera.h"
#include "io/sim/simulated_stylus.h"

namespace flexnav {

namespace {

constexpr double kStylusFle_mm = 0.3;  // the tracked stylus, per axis (1 sigma)
constexpr size_t kPlanTargetEvery = 10;  // the skin registration's targets: every 10th point of the colon midline

// Out over the body's front and flanks: where the skin fiducials go.
const std::vector<Eigen::Vector3d> kSkinDirections = {{1, 0, 0.5}, {-1, 0, 0.5}, {0, -1, 0.8}, {0, -1, -0.8}, {0.7, -1, 0}, {-0.7, -1, 0}};

// One fiducial per direction: the body surface's vertex farthest out along it.
FiducialSet skinFiducials(const std::string& body_mesh) {
  const std::vector<Eigen::Vector3d> points = farthestAlong(readTriangleMesh(body_mesh).points, kSkinDirections);
  FiducialSet set;
  for (const Eigen::Vector3d& p : points) {
    set.labels.push_back("skin_" + std::to_string(set.labels.size() + 1));
    set.points_mm.push_back(p);
  }
  return set;
}

// A registration's fiducials as known (moving) and as seen in the tracker (fixed), those of
// them matched, and its result.
struct Registered {
  FiducialSet known, seen;
  MatchedFiducials pairs;
  RegistrationResult result;
};

Registered registered(const FiducialSet& known, const FiducialSet& matched_known, const FiducialSet& seen, const std::string& what) {
  Registered r{known, seen, matchByLabel(matched_known, seen), {}};
  if (r.pairs.moving.size() < 4) throw std::runtime_error(what + ": only " + std::to_string(r.pairs.moving.size()) + " fiducials found");
  r.result = registerFiducials(r.pairs.moving, r.pairs.fixed, RegistrationMode::kRigid, r.pairs.labels);
  return r;
}

// The cradle's markers, as the stereo camera sees them where they truly are: InstrumentToTracker.
Registered cradleInTracker(const InstrumentConfig& instrument, const Eigen::Isometry3d& true_instrument_to_tracker,
                           std::uint64_t seed, const std::filesystem::path& out, std::vector<std::string>& files) {
  const FiducialSet cradle = cradleMarkers(instrument);
  const FiducialSet seen = seenByStereo(transformedFiducials(cradle, true_instrument_to_tracker), seed, out, files);
  return registered(cradle, withLabelsOf(cradle, seen), seen, "the cradle's markers in the stereo images");
}

// The skin fiducials, as the stylus touches them where they truly are: ModelToTracker.
Registered skinInTracker(const std::string& body_mesh, const Eigen::Isometry3d& true_model_to_tracker, std::uint64_t seed) {
  const FiducialSet skin = skinFiducials(body_mesh);
  const FiducialSet touched = touchedWithStylus(transformedFiducials(skin, true_model_to_tracker), kStylusFle_mm, seed);
  return registered(skin, skin, touched, "the skin fiducials from the digitizer");
}

std::string saved(const std::filesystem::path& path, const FiducialSet& set) {
  writeFiducials(path.string(), set);
  return path.string();
}

// The fiducials in both frames and the transforms, into `out`.
void writeRegistration(const Registered& cradle, const Registered& skin, DemoRegistration& r, const std::filesystem::path& out) {
  r.files.push_back(saved(out / "cradle_fiducials_instrument.csv", cradle.known));
  r.files.push_back(saved(out / "cradle_fiducials_tracker.csv", cradle.seen));
  r.files.push_back(saved(out / "skin_fiducials_model.csv", skin.known));
  r.files.push_back(saved(out / "skin_fiducials_tracker.csv", skin.seen));
  for (const std::string name : {"InstrumentToTracker", "ModelToTracker", "TrackerToModel", "InstrumentToModel"}) {
    const std::string path = (out / (name + ".json")).string();
    writeTransformJson(path, r.transforms.get(name));
    r.files.push_back(path);
  }
}

}  // namespace

DemoRegistration registerThroughTracker(const InstrumentConfig& instrument, const Eigen::Isometry3d& true_instrument_to_model,
                                        const std::string& body_mesh, const std::vector<Eigen::Vector3d>& plan,
                                        std::uint64_t seed, const std::filesystem::path& out) {
  DemoRegistration r;
  std::filesystem::create_directories(out);
  const Eigen::Isometry3d true_model_to_tracker = cradleCameraToModel(instrument, true_instrument_to_model).inverse();
  r.true_transforms.set({"ModelToTracker", true_model_to_tracker.matrix()});
  r.true_transforms.set({"InstrumentToModel", true_instrument_to_model.matrix()});
  const Eigen::Isometry3d true_instrument_to_tracker = r.true_transforms.getIsometry("InstrumentToTracker");
  const std::vector<Eigen::Vector3d> sensors = instrument.straightSensorPositions_mm();

  const Registered cradle = cradleInTracker(instrument, true_instrument_to_tracker, seed, out, r.files);
  r.cradle = {accuracyAtTargets(cradle.result, cradle.pairs.moving, true_instrument_to_tracker, sensors), "the sensors in the cradle"};
  const Registered skin = skinInTracker(body_mesh, true_model_to_tracker, seed + 1);
  r.skin = {accuracyAtTargets(skin.result, skin.pairs.moving, true_model_to_tracker, everyNthPoint(plan, kPlanTargetEvery)),
            "the colon midline, every 10th point"};

  r.transforms.set({"InstrumentToTracker", cradle.result.moving_to_fixed});
  r.transforms.set({"ModelToTracker", skin.result.moving_to_fixed});
  r.instrument_in_model = {composedAccuracyAtTargets(cradle.result, cradle.pairs.moving, skin.result, skin.pairs.moving,
                                                     r.transforms.get("InstrumentToModel").matrix, true_instrument_to_model, sensors),
                           "the sensors in the cradle, in the model (both registrations composed)"};
  writeRegistration(cradle, skin, r, out);
  return r;
}

}  // namespace flexnav
