#include "core/common/key_frames.h"

#include <cmath>

namespace flexnav {

std::vector<size_t> keyFrameIndices(size_t count, int keys) {
  std::vector<size_t> indices;
  if (count == 0) return indices;
  for (int k = 1; k <= keys; ++k) indices.push_back(static_cast<size_t>(std::lround(static_cast<double>(k) * (count - 1) / keys)));
  return indices;
}

}  // namespace flexnav
