#include "io/line_source.h"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace flexnav {

namespace {

// Lines from a file descriptor (file, tty or socket), buffered, with poll() for the timeout.
class DescriptorLines : public LineSource {
 public:
  explicit DescriptorLines(int fd) : fd_(fd) {}
  ~DescriptorLines() override { ::close(fd_); }

  std::optional<std::string> nextLine(double timeout_s) override {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      const size_t end = buffer_.find('\n');
      if (end != std::string::npos) {
        std::string line = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return line;
      }
      if (closed_) {
        if (buffer_.empty()) return std::nullopt;
        std::string last;
        last.swap(buffer_);
        return last;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char chunk[4096];
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n > 0) buffer_.append(chunk, static_cast<size_t>(n));
      else if (n == 0 || (errno != EINTR && errno != EAGAIN)) closed_ = true;
      if (buffer_.size() > kMaxLine && buffer_.find('\n') == std::string::npos) buffer_.clear();  // garbage
    }
  }

 private:
  static constexpr size_t kMaxLine = 1 << 16;
  int fd_;
  std::string buffer_;
  bool closed_ = false;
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
    default: throw std::invalid_argument("unsupported baud rate " + std::to_string(baud));
  }
}

int openSerial(const std::string& path, int baud) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw std::runtime_error(std::strerror(errno));
  if (::isatty(fd)) {
    termios t{};
    ::tcgetattr(fd, &t);
    ::cfmakeraw(&t);  // 8N1, no echo, no line editing
    ::cfsetispeed(&t, baudConstant(baud));
    ::cfsetospeed(&t, baudConstant(baud));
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

}  // namespace

std::unique_ptr<LineSource> LineSource::open(const std::string& address) {
  try {
    if (address.rfind("tcp://", 0) == 0) {
      const std::string rest = address.substr(6);
      const size_t colon = rest.rfind(':');
      if (colon == std::string::npos) throw std::invalid_argument("expected tcp://HOST:PORT");
      return std::make_unique<DescriptorLines>(openTcp(rest.substr(0, colon), rest.substr(colon + 1)));
    }
    const size_t query = address.find("?baud=");
    const std::string path = address.substr(0, query);
    const int baud = query == std::string::npos ? 115200 : std::stoi(address.substr(query + 6));
    return std::make_unique<DescriptorLines>(openSerial(path, baud));
  } catch (const std::exception& e) {
    throw std::runtime_error(address + ": " + e.what());
  }
}

}  // namespace flexnav
