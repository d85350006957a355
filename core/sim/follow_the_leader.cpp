#include "core/sim/follow_the_leader.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexnav {

FollowTheLeaderMotion::FollowTheLeaderMotion(CurvatureCurve path, double instrument_length_mm,
                                             MotionProfile tip_depth_mm)
    : path_(std::move(path)), length_mm_(instrument_length_mm), tip_depth_(std::move(tip_depth_mm)) {}

std::vector<Pose> followTheLeaderFrames(const CurvatureCurve& path, double instrument_length_mm, double tip_depth_mm,
                                        const std::vector<double>& arcs_mm) {
  std::vector<Pose> frames;
  frames.reserve(arcs_mm.size());
  for (double arc : arcs_mm) frames.push_back(path.frameAt(tip_depth_mm - (instrument_length_mm - arc)));
  return frames;
}

std::vector<Pose> FollowTheLeaderMotion::segmentFrames(double t_s,
                                                       const std::vector<double>& arcs_mm) const {
  return followTheLeaderFrames(path_, length_mm_, tip_depth_.valueAt(t_s), arcs_mm);
}

MotionProfile FollowTheLeaderMotion::insertionCycles(double final_depth_mm, double duration_s,
                                                     double still_start_s, double still_end_s) {
  constexpr double kCycle_s = 5.0;
  constexpr double kPullbackFraction = 0.2;  // of each push, as in loop-reducing technique
  const double moving_s = duration_s - still_start_s - still_end_s;
  if (moving_s < kCycle_s) throw std::invalid_argument("insertion needs at least 10 s");
  const int cycles = static_cast<int>(std::floor(moving_s / kCycle_s));
  const double cycle_s = moving_s / cycles;
  const double push = final_depth_mm / cycles / (1.0 - kPullbackFraction);
  MotionProfile depth(0.0);
  depth.hold(still_start_s);
  for (int i = 0; i < cycles; ++i)
    depth.move(push, 0.5 * cycle_s).hold(0.2 * cycle_s)
         .move(-kPullbackFraction * push, 0.15 * cycle_s).hold(0.15 * cycle_s);
  depth.hold(still_end_s);
  return depth;
}

}  // namespace flexnav
