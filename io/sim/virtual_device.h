#pragma once
// A virtual microcontroller on a pseudo-terminal: streams frames of the wire protocol v1 (binary
// frames or text lines), encoded by the firmware's own C99 encoders, in real time, with injected
// CRC failures and lost frames.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/common/raw_counts.h"

#include "core/sim/earth_model.h"
#include "core/sim/mems_error_model.h"

namespace flexnav {

struct VirtualDeviceSettings {
  int sensors = 32;
  double rate_hz = 100.0;
  double seconds = 10.0;
  std::uint64_t seed = 1;
  MemsSpec mems = MemsSpec::icm20948();
  EarthModel earth;
  bool text_lines = false;     // send `$FN1,...*XX` lines instead of binary frames
  double corrupt_rate = 0.0;   // fraction of frames sent with one byte changed (the CRC or checksum fails)
  double drop_rate = 0.0;      // fraction of frames not sent (their sequence numbers are skipped)
  double wait_reader_s = 10.0; // how long to wait for a reader before streaming anyway
  std::string link_path;       // if set, a symlink to the device path, for a fixed name across restarts
  // Told each frame's sequence number and the instant its last byte went to the pty (latencies).
  std::function<void(std::uint16_t sequence, std::chrono::steady_clock::time_point written)> on_frame_written;
  const std::atomic<bool>* stop = nullptr;  // if set, streaming ends early when it turns true
  // The counts to stream, asked for in order, one frame each (a simulated procedure), `frames`
  // of them; unset: the rocking generator for --seconds (core/sim/raw_chain_generator.h).
  std::function<std::vector<RawCounts>(std::uint64_t index)> samples;
  std::uint64_t frames = 0;
  double speed = 1.0;  // frames go out `speed` times faster than their time stamps advance
  // Told each frame's index just before it goes out (to send what else happens at that instant).
  std::function<void(std::uint64_t index)> on_frame_due;
};

struct VirtualDeviceCounts {
  std::uint64_t frames_sent = 0;       // written whole to the pty, corrupted ones included
  std::uint64_t frames_corrupted = 0;  // of those sent, how many had a byte changed
  std::uint64_t frames_dropped = 0;    // skipped on purpose
  std::uint64_t frames_unsent = 0;     // not taken whole by the pty (no reader, or it stalled)
};

/// Opens the pty (and its link), writes its device path as the first line of `device_line`
/// (flushed), streams, lets the reader drain, removes the link and hangs up (the reader sees the
/// end of the stream).
VirtualDeviceCounts runVirtualDevice(const VirtualDeviceSettings& settings, std::ostream& device_line);

/// Waits until the device's `link` (VirtualDeviceSettings::link_path) exists, at most
/// `timeout_s`; false if it did not appear by then.
bool waitForDevice(const std::string& link, double timeout_s);

/// A link path in the temporary folder unique to this process: flexnav_WHAT_PID.tty.
std::string uniqueDeviceLink(const std::string& what);

}  // namespace flexnav
