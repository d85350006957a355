#pragma once
// A pose over time (the tracked base of the instrument), read at any time by linear
// interpolation of position and slerp of orientation; held constant outside its span.
#include <utility>
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

class PoseTrack {
 public:
  PoseTrack() = default;
  /// Throws std::invalid_argument when the times do not increase.
  explicit PoseTrack(std::vector<std::pair<double, Pose>> poses);

  bool empty() const { return poses_.empty(); }
  double firstTime_s() const { return poses_.front().first; }
  double lastTime_s() const { return poses_.back().first; }
  Pose at(double t_s) const;

 private:
  std::vector<std::pair<double, Pose>> poses_;
};

}  // namespace flexnav
