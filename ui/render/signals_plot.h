#pragma once
// The paper's Fig. 3, off-screen with VTK's charts: one sensor's accelerometer and gyroscope
// signals over the procedure, and its trajectory (the reconstruction against the truth) seen
// along the axis across which it moves least.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/samples.h"

namespace flexnav {

struct SignalsPlotData {
  std::string title;
  std::vector<ImuSample> samples;  // one sensor's, calibrated
  std::vector<double> trajectory_t_s;
  std::vector<Eigen::Vector3d> trajectory_mm, true_trajectory_mm;  // at the same times
};

/// The plot as PNG bytes. Needs a display (ensureDisplay); throws std::runtime_error when the
/// data are empty or the rendered picture is blank.
std::string signalsPlotPng(const SignalsPlotData& data, int width = 1500, int height = 1000);

}  // namespace flexnav
