#pragma once
// A series of shapes over time (a recording's, an IMU chain's): how many fall in its first seconds.
#include <cstddef>
#include <vector>

#include "core/shape/shape_tracker.h"

namespace flexnav {

/// The leading shapes at most `seconds` after the first (1 ns of slack for the times' rounding);
/// `seconds` 0 or less: all of them.
std::size_t shapesWithin(const std::vector<TimedShape>& shapes, double seconds);

}  // namespace flexnav
