#include "io/live/device_stream.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "io/recording/replay_source.h"
#include "io/transport/host_clock.h"

namespace flexnav {

namespace {

constexpr double kFirstBackoff_s = 0.1;
constexpr double kMaxBackoff_s = 2.0;
constexpr double kStopCheck_s = 0.05;  // a back-off sleeps in slices this long, so a stop is noticed
constexpr std::size_t kChunkBytes = 1 << 16;

// Sleeps `seconds`, or less when `seconds_left()` runs out first; false when it has.
bool sleepWhile(double seconds, const std::function<double()>& seconds_left) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    const double left = seconds_left();
    if (left <= 0.0) return false;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min({kStopCheck_s, left, seconds})));
  }
  return seconds_left() > 0.0;
}

}  // namespace

const DeviceRegistry& streamDevices() {
  static const DeviceRegistry registry = [] {
    DeviceRegistry r = DeviceRegistry::transports();
    r.add("", "a device path", &ByteSource::openDevicePath);  // not a regular file: that is replay:'s
    r.add(kReplayScheme, "replay:FILE", &openReplay);
    return r;
  }();
  return registry;
}

DeviceStream::DeviceStream(const std::string& address, bool reconnect, WireFormat format, std::size_t sensors)
    : address_(address), reconnect_(reconnect), source_(streamDevices().open(address)), format_(format), sensors_(sensors),
      decoder_(format, sensors),
      backoff_s_(kFirstBackoff_s), chunk_(kChunkBytes) {}

DecoderStats DeviceStream::stats() const { return sumOf(earlier_openings_, decoder_.stats()); }

bool DeviceStream::reopen(const std::function<double()>& seconds_left) {
  for (; sleepWhile(backoff_s_, seconds_left);) {
    backoff_s_ = std::min(2.0 * backoff_s_, kMaxBackoff_s);
    try {
      source_ = streamDevices().open(address_);
    } catch (const std::runtime_error&) {
      continue;  // not there yet
    }
    ++reconnects_;
    earlier_openings_ = stats();
    decoder_ = WireDecoder(format_, sensors_);  // a device reopened may speak the other format: found out again
    clock_.reset();                   // and its clock starts afresh
    return true;
  }
  return false;
}

ReceivedFrames DeviceStream::read(double timeout_s, const std::function<double()>& seconds_left) {
  ReceivedFrames out;
  if (!source_) {
    if (!reconnect_) {
      out.ended = true;
      return out;
    }
    if (!reopen(seconds_left)) return out;
    out.restarted = true;
  }
  const ByteRead got = source_->read(chunk_.data(), chunk_.size(), timeout_s);
  out.received = std::chrono::steady_clock::now();
  out.received_unix_us = unixNow_us();
  out.frames = decoder_.push(chunk_.data(), got.bytes);
  if (!out.frames.empty()) {
    backoff_s_ = kFirstBackoff_s;
    for (const DecodedFrame& frame : out.frames)
      if (frame.clock_restarted) clock_.reset();  // the device's clock started afresh within the opening
    clock_.addRead(out.frames.back().timestamp_us, out.received_unix_us);
    out.newest_unix_us = std::min(out.received_unix_us, clock_.hostTime_us(out.frames.back().timestamp_us));
  }
  out.host_per_device = clock_.hostPerDevice();
  if (got.ended) {
    source_.reset();
    out.ended = !reconnect_;
  }
  return out;
}

}  // namespace flexnav
