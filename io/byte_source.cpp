#include "io/byte_source.h"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "io/replay_source.h"

namespace flexnav {

namespace {

// A file descriptor (file, tty or socket), with poll() for the timeout.
class DescriptorBytes : public ByteSource {
 public:
  explicit DescriptorBytes(int fd) : fd_(fd) {}
  ~DescriptorBytes() override { ::close(fd_); }

  ByteRead read(std::uint8_t* out, std::size_t capacity, double timeout_s) override {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::ceil(std::max(0.0, timeout_s) * 1000.0)));
    if (ready < 0) return {0, errno != EINTR};
    if (ready == 0) return {};
    const ssize_t n = ::read(fd_, out, capacity);
    if (n > 0) return {static_cast<std::size_t>(n), false};
    // 0 is the end of a file or socket; a tty whose other side closed reads EIO or 0.
    if (n == 0 || (errno != EINTR && errno != EAGAIN)) return {0, true};
    return {};
  }

 private:
  int fd_;
};

speed_t baudConstant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: throw std::invalid_argument("unsupported baud rate " + std::to_string(baud));
  }
}

int openSerial(const std::string& path, int baud) {
  const speed_t speed = baudConstant(baud);  // before opening: a bad rate fails without side effects
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw std::runtime_error(std::strerror(errno));
  if (::isatty(fd)) {
    termios t{};
    ::tcgetattr(fd, &t);
    ::cfmakeraw(&t);  // 8N1, no echo, no line editing
    ::cfsetispeed(&t, speed);
    ::cfsetospeed(&t, speed);
    t.c_cflag |= CLOCAL | CREAD;
    ::tcsetattr(fd, TCSANOW, &t);
  }
  return fd;
}

int openTcp(const std::string& host, const std::string& port) {
  addrinfo hints{}, *found = nullptr;
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  if (::getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found) throw std::runtime_error("unknown host");
  const int fd = ::socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  const int ok = fd >= 0 ? ::connect(fd, found->ai_addr, found->ai_addrlen) : -1;
  const int error = errno;
  ::freeaddrinfo(found);
  if (ok != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error(std::string("cannot connect: ") + std::strerror(error));
  }
  return fd;
}

int parseBaud(const std::string& text) {
  std::size_t used = 0;
  int baud = 0;
  try {
    baud = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw std::invalid_argument("bad baud rate '" + text + "'");
  return baud;
}

}  // namespace

std::unique_ptr<ByteSource> ByteSource::open(const std::string& address) {
  try {
    if (address.rfind(kReplayScheme, 0) == 0) {
      const ReplayAddress replay = parseReplayAddress(address.substr(std::strlen(kReplayScheme)));
      try {
        return std::make_unique<ReplaySource>(replay);
      } catch (const std::runtime_error& e) {
        // The reader says "PATH: reason"; the address already names the path.
        const std::string what = e.what(), prefix = replay.path + ": ";
        throw std::runtime_error(what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
      }
    }
    const std::size_t scheme_end = address.find("://");
    if (scheme_end != std::string::npos) {
      const std::string scheme = address.substr(0, scheme_end);
      if (scheme != "tcp")
        throw std::invalid_argument("unknown scheme '" + scheme + "' (use a device path, tcp://HOST:PORT or replay:FILE)");
      const std::string rest = address.substr(scheme_end + 3);
      const std::size_t colon = rest.rfind(':');
      if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
        throw std::invalid_argument("expected tcp://HOST:PORT");
      return std::make_unique<DescriptorBytes>(openTcp(rest.substr(0, colon), rest.substr(colon + 1)));
    }
    const std::size_t query = address.find("?baud=");
    const std::string path = address.substr(0, query);
    const int baud = query == std::string::npos ? 115200 : parseBaud(address.substr(query + 6));
    return std::make_unique<DescriptorBytes>(openSerial(path, baud));
  } catch (const std::exception& e) {
    throw std::runtime_error(address + ": " + e.what());
  }
}

}  // namespace flexnav
