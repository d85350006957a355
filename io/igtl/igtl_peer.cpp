#include "io/igtl/igtl_peer.h"

#include <iostream>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

namespace flexnav {

void logIgtl(const IgtlLog& log, const std::string& line) {
  if (log)
    log(line);
  else
    std::cerr << line + "\n" << std::flush;  // one write: lines of two threads do not interleave
}

std::string peerOf(int fd) {
  sockaddr_in address{};
  socklen_t length = sizeof address;
  char ip[INET_ADDRSTRLEN] = {};
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0 || address.sin_family != AF_INET ||
      !::inet_ntop(AF_INET, &address.sin_addr, ip, sizeof ip))
    return "unknown peer";
  return std::string(ip) + ":" + std::to_string(ntohs(address.sin_port));
}

}  // namespace flexnav
