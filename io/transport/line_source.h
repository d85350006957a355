#pragma once
// Text lines from a device: a file, a serial port (`/dev/ttyUSB0?baud=115200`, raw 8N1), or a
// TCP server (`tcp://HOST:PORT`), read through ByteSource. Used by the digitizer input; each read
// waits at most a timeout.
#include <memory>
#include <optional>
#include <string>

namespace flexnav {

class LineSource {
 public:
  virtual ~LineSource() = default;
  /// The next line without its end of line; nullopt at the end of the stream or after
  /// `timeout_s` without a complete line.
  virtual std::optional<std::string> nextLine(double timeout_s) = 0;

  /// Opens by address; throws std::runtime_error "ADDRESS: reason".
  static std::unique_ptr<LineSource> open(const std::string& address);
};

}  // namespace flexnav
