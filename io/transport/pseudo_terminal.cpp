#include "io/transport/pseudo_terminal.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace flexnav {

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

int millisecondsUntil(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

std::runtime_error systemError(const std::string& what) {
  return std::runtime_error("pseudo-terminal: " + what + ": " + std::strerror(errno));
}

}  // namespace

PseudoTerminal::PseudoTerminal() {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0) throw systemError("posix_openpt");
  if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    ::close(master_);
    throw systemError("grantpt/unlockpt");
  }
  const char* name = ::ptsname(master_);
  if (!name) {
    ::close(master_);
    throw systemError("ptsname");
  }
  slave_path_ = name;
  // Raw mode set through the master applies to the slave: no echo, no line editing, 8 bits.
  termios t{};
  ::tcgetattr(master_, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(master_, TCSANOW, &t);
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  // A master reports POLLHUP only once a slave has been opened and closed: do that once, so
  // that the hang-up clearing later means a reader arrived.
  const int probe = ::open(slave_path_.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  if (probe >= 0) ::close(probe);
}

PseudoTerminal::~PseudoTerminal() { hangUp(); }

void PseudoTerminal::hangUp() {
  if (master_ >= 0) ::close(master_);
  master_ = -1;
}

bool PseudoTerminal::waitForReader(double timeout_s) {
  const auto deadline = after(timeout_s);
  while (true) {
    pollfd p{master_, POLLOUT, 0};
    ::poll(&p, 1, 0);
    if (!(p.revents & POLLHUP)) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // poll() does not wait for a hang-up to end
  }
}

std::size_t PseudoTerminal::write(const std::uint8_t* data, std::size_t length, double deadline_s) {
  const auto deadline = after(deadline_s);
  std::size_t written = 0;
  while (written < length) {
    const ssize_t n = ::write(master_, data + written, length - written);
    if (n > 0) {
      written += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) break;
    if (Clock::now() >= deadline) break;
    pollfd p{master_, POLLOUT, 0};
    ::poll(&p, 1, std::max(1, millisecondsUntil(deadline)));
    if (p.revents & POLLHUP) break;  // no reader: nobody will make room, so do not wait
  }
  return written;
}

void PseudoTerminal::drain(double timeout_s) {
  pollfd p{master_, POLLOUT, 0};
  ::poll(&p, 1, 0);
  if (p.revents & POLLHUP) return;  // the reader is gone: nobody would take the rest
  // The slave's input queue is what the reader has not read yet; watch it through a slave
  // descriptor of our own (it reads nothing, so it takes nothing away).
  const int probe = ::open(slave_path_.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  if (probe < 0) return;
  const auto deadline = after(timeout_s);
  int empty_checks = 0;
  while (empty_checks < 3 && Clock::now() < deadline) {
    int queued = 0;
    if (::ioctl(probe, FIONREAD, &queued) != 0) break;
    empty_checks = queued == 0 ? empty_checks + 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::close(probe);
}

}  // namespace flexnav
