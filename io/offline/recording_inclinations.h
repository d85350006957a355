#pragma once
// A recording's inclinations through the replay smoother (core/orientation/orientation_smoother.h):
// the recording is read once ahead of its shapes, each sensor's series as the shape tracker will
// take it (calibrated, late frames left out), and run forward and backward.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/live/chain_shape_setup.h"

namespace flexnav {

/// Each sensor's up in its own frame at every frame the shape tracker will take (instrument
/// order); none for a recording of more than one segment (the device was reopened: the runs would
/// integrate across the gap), of fewer than two frames, or too long to hold within the memory
/// limit (core/common/memory_bound.h: about 3 hours of 32 sensors at 100 Hz): its replay then
/// takes the forward run's inclination, as before. Throws what reading the recording throws.
std::optional<std::vector<std::vector<Eigen::Vector3d>>> recordingUps(const std::string& path, const ChainShapeSetup& setup);

}  // namespace flexnav
