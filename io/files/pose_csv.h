#pragma once
// A pose stream as CSV: t,x,y,z,qw,qx,qy,qz (s, mm, quaternion local -> world), e.g. the
// instrument's base tracked by the stereo camera, or the simulator's base.csv.
#include <string>

#include "core/common/pose_track.h"

namespace flexnav {

/// Throws std::runtime_error "FILE: reason": missing columns, no rows, non-finite values, a
/// quaternion far from unit length, times that do not increase.
PoseTrack readPoseTrackCsv(const std::string& path);

}  // namespace flexnav
