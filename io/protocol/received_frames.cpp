#include "io/protocol/received_frames.h"

namespace flexnav {

std::uint64_t ReceivedFrames::frameUnix_us(std::size_t k) const {
  constexpr std::uint64_t kMaxBacklog_us = 1'000'000;
  const std::uint64_t newest = frames.back().timestamp_us, own = frames[k].timestamp_us;
  if (own > newest || newest - own > kMaxBacklog_us) return received_unix_us;
  const auto before_us = static_cast<std::uint64_t>(static_cast<double>(newest - own) * host_per_device);
  return before_us < newest_unix_us ? newest_unix_us - before_us : newest_unix_us;
}

}  // namespace flexnav
