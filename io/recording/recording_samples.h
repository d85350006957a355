#pragma once
// A recording's samples as the calibration reads them: per sensor (its place in the frame, as
// `replay --export-csv` numbers it), in m/s^2, rad/s and uT from the instrument stored in the
// recording, on the device clock from the first frame.
#include <map>
#include <string>
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

/// A recording by its name (.fnrec), as `flexnav record` writes them.
bool isRecordingPath(const std::string& path);

/// Throws std::runtime_error "PATH: reason" for a recording without an instrument (its counts
/// have no units), without frames, or with damaged records (their frames would be missing).
std::map<int, std::vector<ImuSample>> samplesOfRecording(const std::string& path);

}  // namespace flexnav
