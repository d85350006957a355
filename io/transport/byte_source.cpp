#include "io/transport/byte_source.h"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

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

// A device is a character device (a serial port, a pseudo-terminal, /dev/null), a FIFO or a
// socket. A regular file read as a frame stream was once decoded as raw bytes (a recording: 4,350
// "frames" and 4,379 resyncs, no warning) and a directory reopened ten times a second, showing
// nothing. (The digitizer reads points from a file on purpose: openPath.)
void refuseNonDevice(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) return;
  char magic[8] = {};
  const bool recording = S_ISREG(st.st_mode) && ::pread(fd, magic, sizeof magic, 0) == 8 && std::memcmp(magic, "FLEXNREC", 8) == 0;
  ::close(fd);
  if (S_ISDIR(st.st_mode)) throw std::runtime_error("a directory, not a device");
  if (recording) throw std::runtime_error("a FlexNav recording, not a device: give replay:PATH to play it");
  throw std::runtime_error("a regular file, not a device (a serial port, a pseudo-terminal, tcp://HOST:PORT or replay:FILE)");
}

int openSerial(const std::string& path, int baud, bool device_only) {
  const speed_t speed = baudConstant(baud);  // before opening: a bad rate fails without side effects
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw std::runtime_error(std::strerror(errno));
  if (device_only) refuseNonDevice(fd);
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

// One address of the host: a non-blocking connect, waited for at most the time left.
int connectWithin(const addrinfo& a, std::chrono::steady_clock::time_point deadline, int& error) {
  const int fd = ::socket(a.ai_family, a.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a.ai_protocol);
  if (fd < 0) return error = errno, -1;
  if (::connect(fd, a.ai_addr, a.ai_addrlen) == 0) return fd;
  error = errno;
  if (error == EINPROGRESS) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, std::max<int>(0, static_cast<int>(left.count()))) == 1) {
      socklen_t size = sizeof error;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size);
      if (error == 0) return fd;
    } else {
      error = ETIMEDOUT;
    }
  }
  ::close(fd);
  return -1;
}

int connectTcp(const std::string& host, const std::string& port) {
  addrinfo hints{}, *found = nullptr;
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  if (::getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found) throw std::runtime_error("unknown host");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(kConnectTimeout_s));
  int fd = -1, error = 0;
  for (const addrinfo* a = found; a && fd < 0; a = a->ai_next) fd = connectWithin(*a, deadline, error);
  ::freeaddrinfo(found);
  if (fd < 0) throw std::runtime_error(std::string("cannot connect: ") + std::strerror(error));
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

std::unique_ptr<ByteSource> ByteSource::openTcp(const std::string& host_port) {
  const std::size_t colon = host_port.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == host_port.size())
    throw std::invalid_argument("expected tcp://HOST:PORT");
  return std::make_unique<DescriptorBytes>(connectTcp(host_port.substr(0, colon), host_port.substr(colon + 1)));
}

namespace {

std::unique_ptr<ByteSource> openAddressPath(const std::string& address, bool device_only) {
  const std::size_t query = address.find("?baud=");
  const std::string path = address.substr(0, query);
  const int baud = query == std::string::npos ? 115200 : parseBaud(address.substr(query + 6));
  return std::make_unique<DescriptorBytes>(openSerial(path, baud, device_only));
}

}  // namespace

std::unique_ptr<ByteSource> ByteSource::openPath(const std::string& address) { return openAddressPath(address, false); }

std::unique_ptr<ByteSource> ByteSource::openDevicePath(const std::string& address) { return openAddressPath(address, true); }

}  // namespace flexnav
