#pragma once
// A tracked stylus touching fiducials, as a digitizer sends them: each point with the stylus's
// localisation error, one `label,x,y,z` line a point over a pseudo-terminal, read back by the
// digitizer reader (io/devices/digitizer.h) as a user's registration takes them.
#include <cstdint>

#include "io/files/fiducials.h"

namespace flexnav {

/// `in_tracker` touched, each coordinate off by a normal error of `fle_mm` per axis (1 sigma,
/// seeded); what the digitizer reader got (fewer points if it got none for `timeout_s`). Throws
/// std::runtime_error when the pseudo-terminal fails.
FiducialSet touchedWithStylus(const FiducialSet& in_tracker, double fle_mm, std::uint64_t seed, double timeout_s = 5.0);

}  // namespace flexnav
