#include "io/sim/virtual_device.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/sim/raw_chain_generator.h"
#include "flexnav_frame.h"
#include "flexnav_text_line.h"
#include "io/transport/pseudo_terminal.h"

namespace flexnav {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kMinWriteWait_s = 0.05;  // a reader may lag 50 ms behind without losing bytes (a TX FIFO)
constexpr double kDrainTimeout_s = 3.0;

enum class Fault { kNone, kCorrupt, kDrop };

class FaultInjector {
 public:
  FaultInjector(const VirtualDeviceSettings& s) : corrupt_(s.corrupt_rate), drop_(s.drop_rate), rng_(s.seed ^ 0x5EEDFA17u) {}

  Fault next() {
    const double u = uniform_(rng_);
    if (u < drop_) return Fault::kDrop;
    if (u < drop_ + corrupt_) return Fault::kCorrupt;
    return Fault::kNone;
  }

  // One byte among the samples changed: CRC-16 catches every single-byte error, and the header
  // (sync, version, type, sensor count) stays intact, so the decoder counts a CRC error and
  // finds the next frame's sync word.
  void corrupt(std::uint8_t* frame, std::size_t sensors) {
    std::uniform_int_distribution<std::size_t> offset(FLEXNAV_HEADER_BYTES, FLEXNAV_HEADER_BYTES + sensors * FLEXNAV_AXES * 2 - 1);
    std::uniform_int_distribution<int> flip(1, 255);
    frame[offset(rng_)] ^= static_cast<std::uint8_t>(flip(rng_));
  }

  // One digit among the counts changed to another digit: the XOR checksum catches every
  // single-byte error, and the line's shape ('$', tag, commas, '*XX', "\r\n") stays intact.
  void corruptLine(std::uint8_t* line, std::size_t length) {
    std::vector<std::size_t> digits;
    int commas = 0;
    for (std::size_t i = 0; i < length && line[i] != FLEXNAV_TEXT_CHECKSUM_MARK; ++i) {
      if (line[i] == ',') ++commas;
      else if (commas >= 4 && line[i] >= '0' && line[i] <= '9') digits.push_back(i);  // past seq, t, N
    }
    std::uniform_int_distribution<std::size_t> pick(0, digits.size() - 1);
    std::uniform_int_distribution<int> add(1, 9);
    std::uint8_t& digit = line[digits[pick(rng_)]];
    digit = static_cast<std::uint8_t>('0' + (digit - '0' + add(rng_)) % 10);
  }

 private:
  double corrupt_, drop_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

// A symlink to the pty while it lives, like a udev rule's stable name for a USB serial port.
class DeviceLink {
 public:
  DeviceLink(const std::string& link, const std::string& target) : link_(link), target_(target) {
    if (link_.empty()) return;
    const std::string temp = link_ + ".tmp." + std::to_string(::getpid());
    std::remove(temp.c_str());
    if (::symlink(target_.c_str(), temp.c_str()) != 0 || std::rename(temp.c_str(), link_.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      std::remove(temp.c_str());
      throw std::runtime_error("cannot create --link " + link_ + ": " + reason);
    }
  }
  ~DeviceLink() {
    if (link_.empty()) return;
    char points_to[4096];
    const ssize_t n = ::readlink(link_.c_str(), points_to, sizeof points_to - 1);
    if (n > 0 && std::string(points_to, static_cast<std::size_t>(n)) == target_) std::remove(link_.c_str());  // still ours
  }
  DeviceLink(const DeviceLink&) = delete;
  DeviceLink& operator=(const DeviceLink&) = delete;

 private:
  std::string link_, target_;
};

std::size_t encode(std::uint64_t index, double rate_hz, const std::vector<RawCounts>& counts, bool text_line,
                   std::vector<std::uint8_t>& frame) {
  std::vector<std::int16_t> samples;
  samples.reserve(counts.size() * FLEXNAV_AXES);
  for (const auto& c : counts) samples.insert(samples.end(), c.begin(), c.end());
  const auto timestamp_us = static_cast<std::uint32_t>(std::llround(static_cast<double>(index) * 1e6 / rate_hz));
  if (text_line)
    return flexnav_encode_text_line(reinterpret_cast<char*>(frame.data()), frame.size(), static_cast<std::uint16_t>(index),
                                    timestamp_us, static_cast<std::uint8_t>(counts.size()), samples.data());
  return flexnav_encode_frame(frame.data(), frame.size(), static_cast<std::uint16_t>(index), timestamp_us,
                              static_cast<std::uint8_t>(counts.size()), samples.data());
}

}  // namespace

VirtualDeviceCounts runVirtualDevice(const VirtualDeviceSettings& s, std::ostream& device_line) {
  PseudoTerminal pty;
  std::optional<DeviceLink> link;
  link.emplace(s.link_path, pty.devicePath());
  device_line << pty.devicePath() << std::endl;
  pty.waitForReader(s.wait_reader_s);  // and stream anyway without one, as a device would

  std::optional<RawChainGenerator> generator;
  if (!s.samples) generator.emplace(s.sensors, s.rate_hz, s.mems, s.earth, s.seed);
  FaultInjector faults(s);
  VirtualDeviceCounts counts;
  std::vector<std::uint8_t> frame(std::max<std::size_t>(FLEXNAV_MAX_FRAME_BYTES, FLEXNAV_TEXT_LINE_MAX_BYTES + 1));
  const auto frames = s.samples ? s.frames : static_cast<std::uint64_t>(std::llround(s.seconds * s.rate_hz));
  const auto period = std::chrono::duration<double>(1.0 / (s.rate_hz * s.speed));
  const auto start = Clock::now();
  for (std::uint64_t i = 0; i < frames && !(s.stop && *s.stop); ++i) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(i));
    std::this_thread::sleep_until(due);
    const std::vector<RawCounts> sample = s.samples ? s.samples(i) : generator->sample(i);  // sampled whether or not it goes out
    if (s.on_frame_due) s.on_frame_due(i);
    const Fault fault = faults.next();
    if (fault == Fault::kDrop) {
      ++counts.frames_dropped;
      continue;
    }
    const std::size_t length = encode(i, s.rate_hz, sample, s.text_lines, frame);
    if (fault == Fault::kCorrupt) {
      if (s.text_lines) faults.corruptLine(frame.data(), length);
      else faults.corrupt(frame.data(), sample.size());
    }
    const std::chrono::duration<double> until_next = due + period - Clock::now();
    if (pty.write(frame.data(), length, std::max(kMinWriteWait_s, until_next.count())) != length) {
      ++counts.frames_unsent;
      continue;
    }
    if (s.on_frame_written) s.on_frame_written(static_cast<std::uint16_t>(i), Clock::now());
    ++counts.frames_sent;
    if (fault == Fault::kCorrupt) ++counts.frames_corrupted;
  }
  pty.drain(kDrainTimeout_s);
  link.reset();  // before the hang-up, so a reconnecting reader finds no stale name
  pty.hangUp();
  return counts;
}

bool waitForDevice(const std::string& link, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (!std::filesystem::exists(link)) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::string uniqueDeviceLink(const std::string& what) {
  return (std::filesystem::temp_directory_path() / ("flexnav_" + what + "_" + std::to_string(::getpid()) + ".tty")).string();
}

}  // namespace flexnav
