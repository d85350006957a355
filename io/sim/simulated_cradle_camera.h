#pragma once
// The simulated stereo camera over the cradle, as the demo's registration sees the instrument:
// the left camera 2 m from the cradle's middle, looking down on it 20 deg off its normal, and six
// ArUco markers in pairs along the cradle, rendered into the stereo pair (io/sim/synthetic_stereo.h),
// detected and triangulated as `flexnav triangulate` does.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/instrument.h"
#include "io/files/fiducials.h"

namespace flexnav {

/// The left camera in the model (OpenCV's camera axes: x right along the cradle, y down, z
/// forward), the instrument's frame (the base in its cradle) at `instrument_to_model`.
Eigen::Isometry3d cradleCameraToModel(const InstrumentConfig& instrument, const Eigen::Isometry3d& instrument_to_model);

/// Six markers in pairs along the cradle (at 6 %, 50 % and 94 % of its length), 70 mm either
/// side of the shaft, in the instrument frame: aruco_0 .. aruco_5.
FiducialSet cradleMarkers(const InstrumentConfig& instrument);

/// The markers at `in_camera` (the left camera's frame) rendered into the stereo pair (seeded
/// image noise), found and triangulated; a marker not found is left out. Writes the pair and the
/// rig into `dir` (stereo_left.png, stereo_right.png, stereo.json) and appends their paths to `files`.
FiducialSet seenByStereo(const FiducialSet& in_camera, std::uint64_t seed, const std::filesystem::path& dir,
                         std::vector<std::string>& files);

}  // namespace flexnav
