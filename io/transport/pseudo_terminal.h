#pragma once
// The device side of a pseudo-terminal pair, standing in for a microcontroller's USB serial port:
// opens the master (posix_openpt, grantpt, unlockpt, raw mode), tells which slave path a reader
// opens, notices when one does, writes without ever blocking the real-time sender, and lets the
// reader drain before it hangs up (Linux drops unread bytes when the master closes).
#include <cstddef>
#include <cstdint>
#include <string>

namespace flexnav {

class PseudoTerminal {
 public:
  PseudoTerminal();  // throws std::runtime_error
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// The path a reader opens, e.g. /dev/pts/3.
  const std::string& devicePath() const { return slave_path_; }

  /// Waits until a reader has the slave open; false after `timeout_s` without one.
  bool waitForReader(double timeout_s);

  /// Writes all of `data` unless the reader stalls past `deadline_s` from now (a full buffer),
  /// or there is no reader and the buffer is full: then the rest is abandoned at once, as a UART
  /// drops bytes nobody takes, and the sender keeps its pace. Returns the bytes written.
  std::size_t write(const std::uint8_t* data, std::size_t length, double deadline_s);

  /// Waits until the reader has taken every byte written, at most `timeout_s`.
  void drain(double timeout_s);

  /// Closes the master: the reader sees the end of the stream (EIO / POLLHUP). Bytes it has not
  /// read yet are lost, so drain() first.
  void hangUp();

 private:
  int master_ = -1;
  std::string slave_path_;
};

}  // namespace flexnav
