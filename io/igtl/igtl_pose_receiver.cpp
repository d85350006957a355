#include "io/igtl/igtl_pose_receiver.h"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "io/transport/host_clock.h"

namespace flexnav {

namespace {

constexpr int kPoll_ms = 100;  // how late a stop may be noticed
constexpr std::uint64_t kMaxOtherMessageBytes = 64u << 20;  // an image stream on the same server is passed over, not refused

float bigEndianFloat(const std::uint8_t* bytes) {
  const auto bits = static_cast<std::uint32_t>(igtlBigEndian(bytes, 4));
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace

IgtlReadRules poseReadRules(const std::string& name) {
  IgtlReadRules rules;
  rules.keep = [name](const IgtlHeader& header) { return header.type == "TRANSFORM" && header.name == name; };
  rules.other_max_bytes = kMaxOtherMessageBytes;
  return rules;
}

// The content: the rotation's columns, then the translation (R11 R21 R31 R12 .. TX TY TZ), float32.
std::optional<TrackerTransform> trackerTransformOf(const IgtlPeerMessage& transform, std::uint64_t received_unix_us) {
  if (transform.content.size() != 48) return std::nullopt;
  float m[12];
  for (int i = 0; i < 12; ++i) m[i] = bigEndianFloat(transform.content.data() + 4 * i);
  TrackerTransform t;
  t.received_unix_us = received_unix_us;
  const double stamped_s = igtlTimestamp_s(transform.header.timestamp);
  t.stamp_unix_us = stamped_s > 0.0 ? static_cast<std::uint64_t>(stamped_s * 1e6 + 0.5) : received_unix_us;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.matrix(r, c) = m[3 * c + r];
    t.matrix(r, 3) = m[9 + r];
  }
  return t;
}

IgtlAddress parseIgtlAddress(const std::string& text) {
  const std::size_t last = text.rfind(':');
  const std::size_t first = last == std::string::npos || last == 0 ? std::string::npos : text.rfind(':', last - 1);
  if (first == std::string::npos || first == 0)
    throw std::invalid_argument("'" + text + "' is not HOST:PORT:NAME (e.g. 127.0.0.1:18944:BaseToTracker)");
  IgtlAddress address;
  address.host = text.substr(0, first);
  address.name = text.substr(last + 1);
  const std::string port = text.substr(first + 1, last - first - 1);
  const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), address.port);
  if (error != std::errc() || end != port.data() + port.size() || address.port < 1 || address.port > 65535)
    throw std::invalid_argument("'" + text + "': the port '" + port + "' is not 1 to 65535");
  if (address.name.empty() || address.name.size() > 20)
    throw std::invalid_argument("'" + text + "': the transform name has 1 to 20 characters");
  return address;
}

IgtlPoseReceiver::IgtlPoseReceiver(IgtlAddress address, std::function<void(const TrackerTransform&)> on_pose, IgtlLog log)
    : address_(std::move(address)), on_pose_(std::move(on_pose)), log_(std::move(log)) {
  thread_ = std::thread([this] { run(); });
}

IgtlPoseReceiver::~IgtlPoseReceiver() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

IgtlPoseReceiverCounts IgtlPoseReceiver::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

void IgtlPoseReceiver::run() {
  double backoff_s = 0.1;
  while (!stop_) {
    const int fd = connectOnce();
    if (fd >= 0) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++counts_.connects;
        counts_.connected = true;
      }
      if (receive(fd)) backoff_s = 0.1;  // a server that sends no pose is not retried at once
      ::close(fd);
      std::lock_guard<std::mutex> lock(mutex_);
      counts_.connected = false;
    }
    for (double waited = 0.0; waited < backoff_s && !stop_; waited += kPoll_ms / 1000.0)
      std::this_thread::sleep_for(std::chrono::milliseconds(kPoll_ms));
    backoff_s = std::min(2.0, backoff_s * 2.0);
  }
}

// A non-blocking connect, so that a host that never answers does not hold up a stop.
int IgtlPoseReceiver::connectOnce() const {
  addrinfo hints{}, *found = nullptr;
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  if (::getaddrinfo(address_.host.c_str(), std::to_string(address_.port).c_str(), &hints, &found) != 0) return -1;
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  int result = fd < 0 ? -1 : ::connect(fd, found->ai_addr, found->ai_addrlen);
  ::freeaddrinfo(found);
  if (fd < 0) return -1;
  if (result != 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    for (int waited = 0; waited < 2000 && !stop_ && ::poll(&p, 1, kPoll_ms) == 0; waited += kPoll_ms) {
    }
    int error = 1;
    socklen_t length = sizeof error;
    if (p.revents & POLLOUT) ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
    result = error == 0 ? 0 : -1;
  }
  if (result != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// Until the server goes, drops it or the receiver stops; true when a pose arrived.
bool IgtlPoseReceiver::receive(int fd) {
  const std::string peer = "OpenIGTLink server " + peerOf(fd);
  logIgtl(log_, peer + ": connected");
  IgtlMessageReader reader(poseReadRules(address_.name));
  std::vector<IgtlPeerMessage> transforms;
  std::uint8_t buffer[65536];
  const std::uint64_t poses_before = counts().poses;
  const IgtlDropCounts before = counts().drops;
  while (!stop_) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, kPoll_ms) <= 0) continue;
    const ssize_t got = ::recv(fd, buffer, sizeof buffer, 0);
    if (got < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (got <= 0) {
      logIgtl(log_, peer + (got == 0 ? ": closed the connection" : ": connection lost: " + std::string(std::strerror(errno))));
      break;
    }
    transforms.clear();
    reader.feed(buffer, static_cast<std::size_t>(got), transforms);
    for (const IgtlPeerMessage& transform : transforms) handle(transform);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      counts_.drops = before + reader.drops();
    }
    if (reader.failed()) {
      logIgtl(log_, peer + ": dropped: " + reader.error());
      break;
    }
  }
  return counts().poses > poses_before;
}

void IgtlPoseReceiver::handle(const IgtlPeerMessage& transform) {
  const std::optional<TrackerTransform> pose = trackerTransformOf(transform, unixNow_us());
  if (!pose) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counts_.poses;
  }
  on_pose_(*pose);
}

}  // namespace flexnav
