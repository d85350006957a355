#pragma once
// The host's wall clock in microseconds since the Unix epoch: what frames' arrivals, OpenIGTLink
// time stamps and tracked poses are placed on.
#include <chrono>
#include <cstdint>

namespace flexnav {

inline std::uint64_t unixNow_us() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::system_clock::now().time_since_epoch()).count());
}

}  // namespace flexnav
