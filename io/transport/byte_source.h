#pragma once
// Bytes from a device: a file, a serial port or pseudo-terminal (`/dev/ttyUSB0?baud=921600`,
// termios raw 8N1), a TCP server (`tcp://HOST:PORT`), or any other kind a DeviceRegistry knows
// (io/transport/device_registry.h). Each read waits at most a timeout, so a reader can stop on
// time even when the device goes quiet.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace flexnav {

// An unreachable host must not block a reader (or the ParaView pipeline thread) for the
// operating system's two minutes.
constexpr double kConnectTimeout_s = 2.0;

struct ByteRead {
  std::size_t bytes = 0;  // 0 with ended == false: the timeout passed without data
  bool ended = false;     // end of file, peer closed, or the tty hung up (pty master closed)
};

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Reads up to `capacity` bytes, waiting at most `timeout_s` for the first of them.
  virtual ByteRead read(std::uint8_t* out, std::size_t capacity, double timeout_s) = 0;

  /// A file, serial port or pseudo-terminal: `PATH[?baud=B]` (115200 by default); throws
  /// std::runtime_error or std::invalid_argument "reason" (no such device, unsupported baud rate).
  static std::unique_ptr<ByteSource> openPath(const std::string& address);
  /// The same, refusing a regular file or a folder: a frame stream comes from a device (a
  /// recording read as raw bytes once gave 4,350 "frames" and 4,379 resyncs without a warning).
  static std::unique_ptr<ByteSource> openDevicePath(const std::string& address);
  /// A TCP server: `HOST:PORT`, connected within `kConnectTimeout_s`; throws as openPath.
  static std::unique_ptr<ByteSource> openTcp(const std::string& host_port);
};

}  // namespace flexnav
