#pragma once
// The shape benchmark's scenario, shared by its test and its benchmark: the 1.6 m instrument
// inserted along the demo colon midline (smoothed to a 30 mm bend radius), ICM-20948-class
// sensors calibrated from their own simulated calibration recording, the base tracked with
// 0.2 mm (and 0.05 deg) noise.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <optional>
#include <random>
#include <string>

#include "core/calibration/sensor_calibration.h"
#include "core/common/pose_track.h"
#include "core/common/units.h"
#include "core/shape/forming_loop.h"
#include "core/shape/shape_pipeline.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/handle_twist.h"
#include "core/sim/scenarios.h"
#include "core/sim/simulated_calibration.h"
#include "io/files/instrument_json.h"
#include "io/files/path_json.h"

namespace flexnav::testing {

struct ShapeScenario {
  InstrumentConfig instrument;
  SimulationResult truth;
  std::map<int, std::vector<ImuSample>> calibrated;
  PoseTrack tracked_base;
  std::shared_ptr<InstrumentMotion> motion;
  std::shared_ptr<const LoopFormingInsertionMotion> loop;  // when a loop forms: its truth
};

inline std::string resourcePath(const std::string& relative) { return std::string(FLEXNAV_SOURCE_DIR) + "/resources/" + relative; }

/// The demo colonoscope (32 sensors 50 mm apart), or `sensors` spaced evenly with the demo's
/// mounting rotations, the last one 25 mm before the tip. `tip_sensor`: the 32-sensor layout whose
/// last sensor is at the tip (resources/instruments/tip_sensor_colonoscope.json).
inline InstrumentConfig shapeInstrument(int sensors, bool tip_sensor = false) {
  if (tip_sensor && sensors != 32) throw std::invalid_argument("the layout with a sensor at the tip has 32 sensors");
  if (tip_sensor) return readInstrumentJson(resourcePath("instruments/tip_sensor_colonoscope.json"));
  const InstrumentConfig demo = readInstrumentJson(resourcePath("instruments/demo_colonoscope.json"));
  if (sensors == static_cast<int>(demo.sensors.size())) return demo;
  InstrumentConfig chain = makeUniformChain(demo.name, demo.length_mm, demo.diameter_mm, sensors,
                                            (demo.length_mm - 25.0) / sensors, 25.0);
  for (int i = 0; i < sensors; ++i) chain.sensors[i].sensor_to_segment = demo.sensors[i].sensor_to_segment;
  chain.base = demo.base;
  return chain;
}

inline PoseTrack noisyTrack(const std::vector<std::pair<double, Pose>>& truth, double sigma_mm, double sigma_deg,
                            std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<std::pair<double, Pose>> track;
  for (const auto& [t, pose] : truth) {
    const Eigen::Vector3d tilt(n(rng), n(rng), n(rng));
    const Eigen::Quaterniond jitter(Eigen::AngleAxisd(sigma_deg * kDegToRad * tilt.norm(), tilt.normalized()));
    track.emplace_back(t, Pose{pose.position_mm + sigma_mm * Eigen::Vector3d(n(rng), n(rng), n(rng)),
                               (pose.orientation * jitter).normalized()});
  }
  return PoseTrack(track);
}

/// The scenario's simulation of `motion` (kept in the scenario) with the instrument's base where
/// the motion starts.
/// `magnets`: beside the path during the procedure, not in the calibration beforehand.
inline ShapeScenario simulatedScenario(InstrumentConfig instrument, std::shared_ptr<InstrumentMotion> motion,
                                       std::uint64_t seed, bool sensor_errors,
                                       const std::vector<MagneticDipole>& magnets = {}) {
  ShapeScenario s;
  s.instrument = std::move(instrument);
  s.motion = std::move(motion);
  SimulationSettings settings;
  settings.seed = seed;
  settings.mems = sensor_errors ? MemsSpec::icm20948() : MemsSpec::ideal();
  s.instrument.base = s.motion->segmentFrames(0.0, {0.0}).front();
  SimulationSettings procedure = settings;
  procedure.earth.magnets = magnets;
  s.truth = simulateChain(*s.motion, s.instrument, procedure);
  std::map<int, std::vector<ImuSample>> raw = bySensor(s.truth.imu);
  s.calibrated = sensor_errors ? applyCalibration(calibrateFromSimulatedTumble(s.instrument, settings), std::move(raw)) : std::move(raw);
  s.tracked_base = noisyTrack(s.truth.base_poses, 0.2, 0.05, seed + 1);
  return s;
}

inline InsertionScenario demoInsertion(const InstrumentConfig& instrument, double seconds, double entry_pitch_deg = std::nan("")) {
  const Polyline anatomy = readPathJson(resourcePath("anatomy/EdinGCA_3D_00090/large_intestine_path.json"));
  const Polyline midline = std::isnan(entry_pitch_deg) ? anatomy : withEntryPitch(anatomy, entry_pitch_deg);
  return makeInsertionScenario(midline, instrument, seconds, 30.0);
}

/// `deformation`: the path bends further during the procedure (none when its gain is 0);
/// `twist`: the handle twisted as `simulate --twist handle` does; `entry_pitch_deg` (not NaN):
/// the path turned to enter that steeply (`simulate --entry-pitch-deg`).
inline ShapeScenario makeShapeScenario(int sensors, double seconds, std::uint64_t seed, bool sensor_errors = true,
                                       const PathDeformation& deformation = {}, bool twist = false,
                                       double entry_pitch_deg = std::nan(""), bool tip_sensor = false) {
  const InstrumentConfig instrument = shapeInstrument(sensors, tip_sensor);
  InsertionScenario insertion = demoInsertion(instrument, seconds, entry_pitch_deg);
  std::unique_ptr<InstrumentMotion> motion =
      deformation.gain != 0.0 ? std::unique_ptr<InstrumentMotion>(makeDeformingInsertionScenario(insertion, instrument, seconds, deformation))
                              : std::move(insertion.motion);
  if (twist) motion = std::make_unique<TwistedMotion>(std::move(motion), handleTwistProfile(seconds, seed));
  return simulatedScenario(instrument, std::move(motion), seed, sensor_errors);
}

/// A magnet (a steel tray, a table's motor) `beside_mm` from the demo insertion's path at the
/// point `at_arc_mm` along it from the entry, on the side (of across the path, above, below) where
/// nothing else of the path, nor the instrument as it starts, comes nearer; its moment
/// `moment_Am2` (0.15 A m^2 gives 30 uT at 100 mm on its axis, the Earth's field is 50)
/// horizontal and across the path.
inline MagneticDipole magnetBesidePath(const InstrumentConfig& instrument, double seconds, double at_arc_mm,
                                       double beside_mm, double moment_Am2) {
  InsertionScenario insertion = demoInsertion(instrument, seconds);
  const Polyline path = insertion.path.knotPositions();
  const std::vector<Pose> start = insertion.motion->segmentFrames(0.0, instrument.sensorArcs_mm());
  const std::vector<double> arcs = cumulativeArcLength(path);
  const size_t k = std::min<size_t>(path.size() - 2, std::lower_bound(arcs.begin(), arcs.end(), at_arc_mm) - arcs.begin());
  const Eigen::Vector3d across = (path[k + 1] - path[k]).cross(Eigen::Vector3d::UnitZ()).normalized();
  MagneticDipole best{path[k] + beside_mm * across, moment_Am2 * across};
  double clearance = 0.0;
  for (const Eigen::Vector3d& side : {across, Eigen::Vector3d(-across), Eigen::Vector3d::UnitZ().eval(), Eigen::Vector3d(-Eigen::Vector3d::UnitZ())}) {
    const Eigen::Vector3d at = path[k] + beside_mm * side;
    double nearest = distanceToPolyline(at, path);
    for (const Pose& sensor : start) nearest = std::min(nearest, (sensor.position_mm - at).norm());
    if (nearest > clearance) clearance = nearest, best.position_mm = at;
  }
  return best;
}

/// The demo insertion (no twist, no loop) with `magnets` beside its path.
inline ShapeScenario makeMagnetScenario(int sensors, double seconds, std::uint64_t seed,
                                        const std::vector<MagneticDipole>& magnets) {
  const InstrumentConfig instrument = shapeInstrument(sensors);
  return simulatedScenario(instrument, std::move(demoInsertion(instrument, seconds).motion), seed, true, magnets);
}

/// The insertion while a loop forms (`simulate --loop-bulge-mm`), the handle twisted or not.
inline ShapeScenario makeLoopScenario(int sensors, double seconds, std::uint64_t seed, const LoopFormation& loop,
                                      bool twist = false, bool tip_sensor = false) {
  const InstrumentConfig instrument = shapeInstrument(sensors, tip_sensor);
  const InsertionScenario insertion = demoInsertion(instrument, seconds);
  std::unique_ptr<InstrumentMotion> motion = makeLoopFormingInsertionScenario(insertion, instrument, seconds, loop);
  if (twist) motion = std::make_unique<TwistedMotion>(std::move(motion), handleTwistProfile(seconds, seed));
  ShapeScenario s = simulatedScenario(instrument, std::move(motion), seed, true);
  s.loop = makeLoopFormingInsertionScenario(insertion, instrument, seconds, loop);  // the same loop, for its truth
  return s;
}

// The forming-loop events of live shapes against the loop's truth: when it was first reported,
// when it was said to have begun, and the tip lag's error while it was held (up to the truth's
// relaxed time). Without a loop, the number of events reported (none is right).
struct LoopEventCheck {
  double reported_s = -1.0, began_s = -1.0, lag_rms_mm = 0.0, lag_max_mm = 0.0;
  int events = 0;
};

inline LoopEventCheck checkLoopEvents(const std::vector<TimedShape>& shapes, const InstrumentConfig& instrument,
                               const LoopFormingInsertionMotion* truth) {
  LoopEventCheck check;
  FormingLoopDetector detector;
  bool held = false;
  double sum = 0.0;
  int compared = 0;
  for (const TimedShape& shape : shapes) {
    const std::optional<FormingLoop> loop = detector.update(shape.t_s, shape.depth_mm, instrument.sensorArcs_mm(), shape.slips_mm);
    if (loop && !held) ++check.events;
    held = loop.has_value();
    if (!loop || !truth) continue;
    if (check.reported_s < 0.0) check.reported_s = shape.t_s, check.began_s = loop->began_s;
    if (shape.t_s > truth->loop().relaxed_s) continue;
    const double error = loop->tip_lag_mm - truth->tipLag_mm(shape.t_s);
    sum += error * error;
    ++compared;
    check.lag_max_mm = std::max(check.lag_max_mm, std::abs(error));
  }
  check.lag_rms_mm = compared ? std::sqrt(sum / compared) : 0.0;
  return check;
}

}  // namespace flexnav::testing
