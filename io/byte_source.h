#pragma once
// Bytes from a device: a file, a serial port or pseudo-terminal (`/dev/ttyUSB0?baud=921600`,
// termios raw 8N1), a TCP server (`tcp://HOST:PORT`), or a recording played back
// (`replay:FILE[?speed=S]`, io/replay_source.h). Each read waits at most a timeout, so a
// reader can stop on time even when the device goes quiet.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace flexnav {

struct ByteRead {
  std::size_t bytes = 0;  // 0 with ended == false: the timeout passed without data
  bool ended = false;     // end of file, peer closed, or the tty hung up (pty master closed)
};

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Reads up to `capacity` bytes, waiting at most `timeout_s` for the first of them.
  virtual ByteRead read(std::uint8_t* out, std::size_t capacity, double timeout_s) = 0;

  /// Opens by address; throws std::runtime_error "ADDRESS: reason" (no such device, unknown
  /// scheme, unsupported baud rate, nobody listening, not a recording, bad replay speed).
  static std::unique_ptr<ByteSource> open(const std::string& address);
};

}  // namespace flexnav
