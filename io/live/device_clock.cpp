#include "io/live/device_clock.h"

#include <algorithm>
#include <cmath>

namespace flexnav {

namespace {

constexpr std::uint64_t kWindow_us = 2'000'000;       // a busy spell shorter than this is seen through
constexpr std::size_t kMaxReads = 4096;               // reads of 1 frame at 1 kHz fill 2 s twice
constexpr std::uint64_t kSpanNeeded_us = 1'000'000;  // the reads' jitter is then a per mille of the ratio

double difference(std::uint64_t a, std::uint64_t b) { return static_cast<double>(a) - static_cast<double>(b); }

}  // namespace

void DeviceClock::addRead(std::uint64_t newest_stamp_us, std::uint64_t arrival_unix_us) {
  if (!recent_.empty() && newest_stamp_us < recent_.back().stamp_us) reset();  // the device's clock started again
  if (!first_) first_ = Read{newest_stamp_us, arrival_unix_us};
  recent_.push_back({newest_stamp_us, arrival_unix_us});
  while (recent_.size() > kMaxReads || recent_.front().stamp_us + kWindow_us < newest_stamp_us) recent_.pop_front();
  const Read& least = leastDelayed();
  if (least.stamp_us >= first_->stamp_us + kSpanNeeded_us && least.arrival_us > first_->arrival_us)
    ratio_ = std::clamp(difference(least.arrival_us, first_->arrival_us) / difference(least.stamp_us, first_->stamp_us), 1e-3, 1e3);
}

// The read whose arrival, taken back to the first read's stamp by the ratio, is the earliest.
const DeviceClock::Read& DeviceClock::leastDelayed() const {
  return *std::min_element(recent_.begin(), recent_.end(), [this](const Read& a, const Read& b) {
    return difference(a.arrival_us, b.arrival_us) < ratio_ * difference(a.stamp_us, b.stamp_us);
  });
}

std::uint64_t DeviceClock::hostTime_us(std::uint64_t stamp_us) const {
  if (recent_.empty()) return 0;
  const Read& least = leastDelayed();
  const double host = static_cast<double>(least.arrival_us) + ratio_ * difference(stamp_us, least.stamp_us);
  return host <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(host));
}

void DeviceClock::reset() {
  first_.reset();
  recent_.clear();
  ratio_ = 1.0;
}

}  // namespace flexnav
