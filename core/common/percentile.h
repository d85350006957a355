#pragma once
// The p-quantile (0..1) of a sample, the nearest rank on (n - 1): latencies' p50 and p99.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace flexnav {

/// 0 for no values.
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(p * static_cast<double>(values.size() - 1))];
}

}  // namespace flexnav
