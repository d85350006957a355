#pragma once
// One memory limit for a run, checked from its inputs before it allocates: a typo in an input
// (an instrument 1e9 mm long, 4000 Hz for an hour) gets one line with the figure and the limit
// instead of gigabytes taken and a bare std::bad_alloc.
#include <string>

namespace flexnav {

// The machine class FlexNav runs on has 24 GB, shared with 3D Slicer or ParaView (a few GB with a
// CT), the desktop and the other flexnav runs of a session (record, serve-igtl, render at once).
// 4 GB a run leaves them room; the largest real jobs take far less (a 10 min recording of 32
// sensors at 100 Hz simulates in 0.3 GB).
constexpr double kMemoryLimit_bytes = 4e9;

/// "38.4 GB", "640 MB", "4 GB": three significant digits in the unit that keeps it under 1000.
std::string bytesText(double bytes);

/// Throws std::invalid_argument "WHAT needs 12 GB, over the 4 GB limit" when `bytes` is over it.
void checkMemoryBound(const std::string& what, double bytes, double limit_bytes = kMemoryLimit_bytes);

}  // namespace flexnav
