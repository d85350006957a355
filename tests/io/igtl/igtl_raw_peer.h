#pragma once
// Hostile OpenIGTLink peers made of plain sockets: a server that hands each connection the bytes
// of its script (a forged header, then good messages on the next connection) and holds it open,
// a client that sends bytes and never reads; OpenIGTLink bytes forged field by field; the log
// lines a receiver or server leaves.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "io/igtl/igtl_header.h"
#include "io/igtl/igtl_messages.h"
#include "io/igtl/igtl_peer.h"

namespace flexnav::testing {

using Bytes = std::vector<std::uint8_t>;

inline void putBigEndian(Bytes& bytes, std::size_t at, std::uint64_t value, int count) {
  for (int i = count - 1; i >= 0; --i, value >>= 8) bytes[at + i] = static_cast<std::uint8_t>(value & 0xff);
}

/// A v1 header of `type` and `name` announcing `body_bytes`, its CRC field `crc`.
inline Bytes forgedHeader(const std::string& type, const std::string& name, std::uint64_t body_bytes, std::uint64_t crc = 0) {
  Bytes header(kIgtlHeaderBytes, 0);
  putBigEndian(header, 0, 1, 2);
  std::copy(type.begin(), type.end(), header.begin() + 2);
  std::copy(name.begin(), name.end(), header.begin() + 14);
  putBigEndian(header, 42, body_bytes, 8);
  putBigEndian(header, 50, crc, 8);
  return header;
}

/// A TRANSFORM packed by the OpenIGTLink library, the tool at x = `x_mm`.
inline Bytes transformBytes(const std::string& name, double x_mm, std::uint64_t unix_us) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose(0, 3) = x_mm;
  Bytes bytes;
  appendTransform(bytes, name, pose, unix_us);
  return bytes;
}

inline void append(Bytes& to, const Bytes& bytes) { to.insert(to.end(), bytes.begin(), bytes.end()); }

inline void sendAll(int fd, const Bytes& bytes) {
  for (std::size_t sent = 0; sent < bytes.size();) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;  // the peer went: what it was sent is what it got
    sent += static_cast<std::size_t>(n);
  }
}

inline int loopbackSocket(int port, bool listen) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in in{};
  in.sin_family = AF_INET;
  in.sin_port = htons(static_cast<std::uint16_t>(port));
  in.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = listen ? ::bind(fd, reinterpret_cast<sockaddr*>(&in), sizeof in) == 0 && ::listen(fd, 64) == 0
                         : ::connect(fd, reinterpret_cast<sockaddr*>(&in), sizeof in) == 0;
  if (!ok) {
    ::close(fd);
    throw std::runtime_error("no loopback socket");
  }
  return fd;
}

/// Connection i gets scripts[i] (nothing beyond the scripts) and is held open until the server goes.
class RawScriptServer {
 public:
  explicit RawScriptServer(std::vector<Bytes> scripts) : scripts_(std::move(scripts)), listen_fd_(loopbackSocket(0, true)) {
    sockaddr_in in{};
    socklen_t length = sizeof in;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&in), &length);
    port_ = ntohs(in.sin_port);
    thread_ = std::thread([this] { run(); });
  }
  ~RawScriptServer() {
    stop_ = true;
    thread_.join();
    for (int fd : held_) ::close(fd);
    ::close(listen_fd_);
  }
  int port() const { return port_; }
  int connections() const { return connections_; }

 private:
  void run() {
    while (!stop_) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      const int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) continue;
      const std::size_t i = static_cast<std::size_t>(connections_++);
      if (i < scripts_.size()) sendAll(fd, scripts_[i]);
      held_.push_back(fd);
    }
  }

  std::vector<Bytes> scripts_;
  int listen_fd_, port_ = 0;
  std::vector<int> held_;
  std::atomic<int> connections_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// Connects, sends what it is told, never reads.
class RawClient {
 public:
  explicit RawClient(int port) : fd_(loopbackSocket(port, false)) {}
  ~RawClient() { ::close(fd_); }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;
  void send(const Bytes& bytes) { sendAll(fd_, bytes); }
  /// "127.0.0.1:PORT", as the server's log names this client.
  std::string address() const {
    sockaddr_in in{};
    socklen_t length = sizeof in;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&in), &length);
    return "127.0.0.1:" + std::to_string(ntohs(in.sin_port));
  }

 private:
  int fd_;
};

/// Collects the log lines of a receiver or server (their threads write them).
class LogLines {
 public:
  IgtlLog sink() {
    return [this](const std::string& line) {
      std::lock_guard<std::mutex> lock(mutex_);
      lines_.push_back(line);
    };
  }
  std::vector<std::string> lines() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return lines_;
  }
  /// How many lines contain `text`.
  int count(const std::string& text) const {
    const std::vector<std::string> all = lines();
    return static_cast<int>(std::count_if(all.begin(), all.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; }));
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> lines_;
};

}  // namespace flexnav::testing
