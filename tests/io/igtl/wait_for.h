#pragma once
// Polls until `done` holds or `seconds` pass: the network tests wait for a peer's thread. And
// how long a receiver or server takes to stop (it promises 0.1 s, a hostile peer connected or not).
#include <chrono>
#include <functional>
#include <memory>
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

template <typename Peer>
double secondsToDestroy(std::unique_ptr<Peer>& peer) {
  const auto start = std::chrono::steady_clock::now();
  peer.reset();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace flexnav::testing
