#pragma once
// The demo's registration, as the paper's section 4 does it before a procedure, in a tracker
// frame of its own (the stereo camera's left camera, 2 m from the cradle, looking down on it):
//  - the cradle's fiducials (ArUco markers along the 1.6 m cradle, known in the instrument frame)
//    seen by the simulated stereo camera, detected in its rendered images and triangulated:
//    InstrumentToTracker;
//  - skin fiducials on the CT body surface touched with a tracked stylus, sent over a pseudo-
//    terminal by the simulated digitizer as `label,x,y,z` lines: ModelToTracker;
//  - the transform graph composes TrackerToModel (where the tracked shapes go) and InstrumentToModel.
// Each with its FRE, its predicted TRE (the FLE estimated from the FRE) and the true TRE.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/instrument.h"
#include "core/registration/transform_graph.h"
#include "core/registration/registration_accuracy.h"

namespace flexnav {

struct RegistrationFigures : RegistrationAccuracy {
  std::string targets;  // what the targets are
};

struct DemoRegistration {
  TransformGraph transforms;       // InstrumentToTracker and ModelToTracker as registered
  TransformGraph true_transforms;  // ModelToTracker and InstrumentToModel as the simulator has them
  RegistrationFigures cradle, skin, instrument_in_model;
  std::vector<std::string> files;  // images, fiducials and transforms written
};

/// `true_instrument_to_model` is the instrument frame (the base in its cradle) in the model;
/// `body_mesh` the CT body surface; `plan` the colon midline (the skin registration's targets).
/// Writes into `out`.
DemoRegistration registerThroughTracker(const InstrumentConfig& instrument, const Eigen::Isometry3d& true_instrument_to_model,
                                        const std::string& body_mesh, const std::vector<Eigen::Vector3d>& plan,
                                        std::uint64_t seed, const std::filesystem::path& out);

}  // namespace flexnav
