#pragma once
// The paper's Fig. 2, off-screen with VTK: on the left the raw samples as a point cloud on the
// fitted ellipsoid beside the reference sphere (small dots); on the right the calibrated samples
// on the reference sphere, coloured by their norm error.
#include <string>
#include <vector>

#include "core/calibration/ellipsoid_model.h"

namespace flexnav {

/// The plot as PNG bytes. Needs a display (ensureDisplay); throws std::runtime_error when the
/// rendered picture is blank.
std::string calibrationPlotPng(const std::vector<Eigen::Vector3d>& raw, const EllipsoidCalibration& calibration,
                               const std::string& title);

}  // namespace flexnav
