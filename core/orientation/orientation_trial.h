#pragma once
// One recorded or simulated series with its reference orientation: what an orientation filter's
// settings are scored on (BROAD trials, simulated cases).
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/samples.h"

namespace flexnav {

struct OrientationTrial {
  std::string name;
  std::vector<ImuSample> samples;
  std::vector<Eigen::Quaterniond> reference;  // sensor to ENU, one per sample (NaN where unknown)
  std::vector<bool> counts;                   // the samples scored
};

}  // namespace flexnav
