#pragma once
// A device's decoded frames, from an address that may go away and come back (a USB serial port
// whose cable is pulled, a virtual device restarted under the same --link name): reads with a
// timeout so a reader stops on time, and, when asked to, reopens the device with back-off
// (0.1 s doubling to 2 s). Each opening gets a fresh decoder: a restarted device's sequence and
// clock need not continue the last ones.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/live/device_clock.h"
#include "io/protocol/received_frames.h"
#include "io/protocol/wire_decoder.h"
#include "io/transport/device_registry.h"

namespace flexnav {

/// The devices a stream can come from: the transports and a recording (`replay:FILE[?speed=S]`).
const DeviceRegistry& streamDevices();

class DeviceStream {
 public:
  /// Opens `address` (streamDevices()); a bad address throws std::runtime_error. `sensors`: the
  /// count every frame must have (the instrument's), 0: the first frame's; others are refused.
  DeviceStream(const std::string& address, bool reconnect, WireFormat format = WireFormat::kAuto, std::size_t sensors = 0);

  /// Waits at most `timeout_s` for bytes and decodes them. A device that went away is reopened
  /// first (with reconnect), trying while `seconds_left()` is positive.
  ReceivedFrames read(double timeout_s, const std::function<double()>& seconds_left);

  /// The decoders' counts, summed over every opening.
  DecoderStats stats() const;
  int reconnects() const { return reconnects_; }
  /// False once the device hung up, until it is opened again.
  bool open() const { return source_ != nullptr; }
  /// Binary or text as the device's stream settled it (kAuto before its first intact frame).
  WireFormat format() const { return decoder_.format(); }
  const std::string& address() const { return address_; }

 private:
  bool reopen(const std::function<double()>& seconds_left);

  std::string address_;
  bool reconnect_;
  std::unique_ptr<ByteSource> source_;
  WireFormat format_;
  std::size_t sensors_;
  WireDecoder decoder_;           // of the device as opened last
  DecoderStats earlier_openings_;
  int reconnects_ = 0;
  // Grows with every opening that ended without a frame (a file, /dev/null), so such an address is
  // not reopened ten times a second; back to the first step once frames arrive.
  double backoff_s_;
  std::vector<std::uint8_t> chunk_;
  DeviceClock clock_;  // of this opening
};

}  // namespace flexnav
