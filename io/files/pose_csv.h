#pragma once
// A pose stream as CSV: t,x,y,z,qw,qx,qy,qz (s, mm, quaternion local -> world), e.g. the
// instrument's base tracked by the stereo camera, or the simulator's base.csv.
#include <string>
#include <utility>
#include <vector>

#include "core/common/pose_track.h"

namespace flexnav {

/// Throws std::runtime_error "FILE: reason": missing columns, no rows, non-finite values, a
/// quaternion far from unit length, times that do not increase.
PoseTrack readPoseTrackCsv(const std::string& path);

/// The CSV text of timed poses (s, mm with 4 decimals, quaternions with 9).
std::string poseTrackCsv(const std::vector<std::pair<double, Pose>>& poses);

}  // namespace flexnav
