#pragma once
// Where the embedded default lives: the source tree's resources/ (set at build time), or the
// folder named by the FLEXNAV_RESOURCES environment variable.
#include <string>

namespace flexnav {

std::string resourcePath(const std::string& relative);

}  // namespace flexnav
