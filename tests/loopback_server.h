#pragma once
// A TCP server on 127.0.0.1 at a free port, for tests of the TCP transports: the test's device
// thread accepts one client on it and sends what the device would.
#include <stdexcept>
#include <string>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace flexnav::testing {

class LoopbackServer {
 public:
  LoopbackServer() : socket_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    if (socket_ < 0 || ::bind(socket_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        ::getsockname(socket_, reinterpret_cast<sockaddr*>(&address), &length) != 0 || ::listen(socket_, 1) != 0)
      throw std::runtime_error("no loopback TCP server");
    port_ = ntohs(address.sin_port);
  }
  ~LoopbackServer() { ::close(socket_); }
  LoopbackServer(const LoopbackServer&) = delete;
  LoopbackServer& operator=(const LoopbackServer&) = delete;

  /// The address for ByteSource / LineSource: tcp://127.0.0.1:PORT.
  std::string address() const { return "tcp://127.0.0.1:" + std::to_string(port_); }
  int port() const { return port_; }
  /// Waits for the one client; the caller closes the descriptor it gets.
  int acceptClient() const { return ::accept(socket_, nullptr, nullptr); }

 private:
  int socket_;
  int port_ = 0;
};

}  // namespace flexnav::testing
