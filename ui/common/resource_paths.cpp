#include "ui/common/resource_paths.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace flexnav {

std::string resourcePath(const std::string& relative) {
  const char* override_dir = std::getenv("FLEXNAV_RESOURCES");
  const std::filesystem::path root = override_dir ? override_dir : FLEXNAV_RESOURCE_DIR;
  const std::filesystem::path path = root / relative;
  if (!std::filesystem::exists(path))
    throw std::runtime_error("embedded resource missing: " + path.string() +
                             " (set FLEXNAV_RESOURCES to the project's resources/ folder)");
  return path.string();
}

}  // namespace flexnav
