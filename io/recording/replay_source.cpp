#include "io/recording/replay_source.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace flexnav {

ReplayAddress parseReplayAddress(const std::string& rest) {
  ReplayAddress address;
  const std::size_t query = rest.rfind("?speed=");
  address.path = rest.substr(0, query);
  if (address.path.empty()) throw std::invalid_argument("expected replay:PATH[?speed=S]");
  if (query != std::string::npos) {
    const std::string text = rest.substr(query + 7);
    std::size_t used = 0;
    double speed = -1.0;
    try {
      speed = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(speed) || speed < 0.0)
      throw std::invalid_argument("bad speed '" + text + "' (S > 0 scales real time, 0 is as fast as possible)");
    address.speed = speed;
  }
  return address;
}

std::unique_ptr<ByteSource> openReplay(const std::string& rest) {
  const ReplayAddress replay = parseReplayAddress(rest);
  try {
    return std::make_unique<ReplaySource>(replay);
  } catch (const std::runtime_error& e) {
    // The reader says "PATH: reason"; the address already names the path.
    const std::string what = e.what(), prefix = replay.path + ": ";
    throw std::runtime_error(what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  }
}

ReplaySource::ReplaySource(const ReplayAddress& address) : reader_(address.path), speed_(address.speed) {
  loadNext();  // a recording without frames ends at the first read
}

bool ReplaySource::loadNext() {
  DecodedFrame frame;
  std::uint64_t unix_us = 0;
  has_pending_ = false;
  pending_offset_ = 0;
  if (ended_ || !reader_.nextFrame(frame, &unix_us, &pending_) || reader_.segment() > 0) {
    ended_ = true;
    return false;
  }
  if (!have_first_) {
    first_unix_us_ = last_unix_us_ = unix_us;
    have_first_ = true;
  }
  last_unix_us_ = std::max(last_unix_us_, unix_us);
  pending_unix_us_ = last_unix_us_;
  has_pending_ = true;
  return true;
}

ReplaySource::Clock::time_point ReplaySource::dueTime() const {
  if (speed_ <= 0.0) return start_;
  const double offset_s = static_cast<double>(pending_unix_us_ - first_unix_us_) * 1e-6 / speed_;
  return start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(offset_s));
}

ByteRead ReplaySource::read(std::uint8_t* out, std::size_t capacity, double timeout_s) {
  if (!started_) {  // the clock starts at the first read: the reader is there
    started_ = true;
    start_ = Clock::now();
  }
  if (!has_pending_) return {0, true};
  const auto now = Clock::now();
  const auto due = dueTime();
  if (due > now) {
    const auto deadline = now + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(std::max(0.0, timeout_s)));
    if (due > deadline) {
      std::this_thread::sleep_until(deadline);
      return {};
    }
    std::this_thread::sleep_until(due);
  }
  // Hand out every frame that is due by now, as many bytes as fit.
  std::size_t used = 0;
  while (has_pending_ && used < capacity && dueTime() <= Clock::now()) {
    const std::size_t n = std::min(capacity - used, pending_.size() - pending_offset_);
    std::memcpy(out + used, pending_.data() + pending_offset_, n);
    used += n;
    pending_offset_ += n;
    if (pending_offset_ == pending_.size()) loadNext();
  }
  return {used, false};
}

}  // namespace flexnav
