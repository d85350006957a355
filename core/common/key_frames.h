#pragma once
// Key frames spread evenly over a run of `count` frames, as a report shows a replay in a few
// pictures: the k-th of `keys` at round(k (count - 1) / keys), k = 1..keys, the last frame always
// among them.
#include <cstddef>
#include <vector>

namespace flexnav {

/// Empty for no frames or no keys.
std::vector<size_t> keyFrameIndices(size_t count, int keys);

}  // namespace flexnav
