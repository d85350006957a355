#pragma once
// Polls until `done` holds or `seconds` pass: the network tests wait for a peer's thread.
#include <chrono>
#include <functional>
#include <thread>

namespace flexnav::testing {

inline bool waitFor(const std::function<bool()>& done, double seconds = 5.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace flexnav::testing
