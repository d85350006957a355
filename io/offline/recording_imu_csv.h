#pragma once
// A recording back out as the IMU chain CSV t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz the rest of the
// pipeline reads (`flexnav replay --export-csv`): t from the first frame (io/recording/timed_frames.h,
// late frames passed over), one row per sensor per frame; m/s^2, rad/s, uT from the recorded
// instrument's raw scale, or raw int16 counts without one. # comment lines say which, and the
// recording's damage.
#include <cstdint>
#include <string>

#include "io/recording/recording.h"

namespace flexnav {

/// Writes `csv_path` atomically and returns its rows; `damage` as scanRecordingDamage found it.
/// Throws StopRequested when a stop is asked (nothing is placed then).
std::uint64_t exportImuChainCsv(const std::string& recording, const std::string& csv_path, const RecordingDamage& damage);

}  // namespace flexnav
