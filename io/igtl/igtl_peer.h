#pragma once
// Who is at the other end of an OpenIGTLink connection, and where its events are told: one line
// per connect, refusal and drop, naming the peer, so that a dropped client is never silent.
#include <functional>
#include <string>

namespace flexnav {

using IgtlLog = std::function<void(const std::string& line)>;

/// `line` to `log`, or to stderr when `log` is empty.
void logIgtl(const IgtlLog& log, const std::string& line);

/// The peer of a connected socket as IP:PORT ("unknown peer" when the socket has none).
std::string peerOf(int fd);

}  // namespace flexnav
