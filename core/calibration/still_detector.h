#pragma once
// Finds the samples taken at rest (quasi-static): the variance of each axis over a centred
// window is below `factor` times the quietest quarter of the recording's window variances.
// Adaptive on purpose: it needs no noise figure, works on counts, g, m/s^2 or rad/s alike, and
// on hand-held recordings keeps the steadiest samples.
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct StillDetectorSettings {
  int window = 25;       // samples (0.25 s at 100 Hz)
  double factor = 4.0;   // times the 25th-percentile window variance
};

std::vector<bool> detectStill(const std::vector<Eigen::Vector3d>& samples,
                              const StillDetectorSettings& settings = {});

}  // namespace flexnav
