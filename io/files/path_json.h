#pragma once
// Planned paths (e.g. a colon midline) as JSON: {"n": N, "points": [[x, y, z], ...]} in mm.
#include <string>

#include "core/geometry/polyline.h"

namespace flexnav {

/// Throws std::runtime_error "FILE: what is wrong" (missing points, non-numbers, < 2 points).
Polyline readPathJson(const std::string& path);

}  // namespace flexnav
