#pragma once
// The paper's Fig. 2, off-screen with VTK: on the left the raw samples as a point cloud on the
// fitted ellipsoid beside the reference sphere (small dots); on the right the calibrated samples
// on the reference sphere, coloured by their norm error.
#include <string>
#include <vector>

#include "core/calibration/ellipsoid_model.h"

namespace flexnav {

/// Needs a display (ensureDisplay). Writes the PNG atomically; throws std::runtime_error.
void renderCalibrationPlot(const std::vector<Eigen::Vector3d>& raw, const EllipsoidCalibration& calibration,
                           const std::string& title, const std::string& png_path);

}  // namespace flexnav
