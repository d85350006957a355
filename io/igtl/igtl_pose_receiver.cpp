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

#include <igtlMessageHeader.h>
#include <igtlTransformMessage.h>
#include <igtl_header.h>

#include "io/transport/host_clock.h"

namespace flexnav {

namespace {

constexpr int kPoll_ms = 100;  // how late a stop may be noticed
constexpr std::size_t kMaxMessageBytes = 64u << 20;  // an image stream on the same server is passed over, not refused

Eigen::Matrix4d matrixOf(igtl::TransformMessage* message) {
  igtl::Matrix4x4 m;
  message->GetMatrix(m);
  Eigen::Matrix4d matrix;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix(r, c) = m[r][c];
  return matrix;
}

}  // namespace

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

IgtlPoseReceiver::IgtlPoseReceiver(IgtlAddress address, std::function<void(const TrackerTransform&)> on_pose)
    : address_(std::move(address)), on_pose_(std::move(on_pose)) {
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
      backoff_s = 0.1;
      receive(fd);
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

void IgtlPoseReceiver::receive(int fd) {
  std::vector<std::uint8_t> in;
  std::uint8_t buffer[65536];
  while (!stop_) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, kPoll_ms) <= 0) continue;
    const ssize_t got = ::recv(fd, buffer, sizeof buffer, 0);
    if (got == 0 || (got < 0 && errno != EAGAIN && errno != EINTR)) return;  // the server went away
    if (got > 0) in.insert(in.end(), buffer, buffer + got);
    std::size_t used = 0;
    while (in.size() - used >= static_cast<std::size_t>(IGTL_HEADER_SIZE)) {
      igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
      header->InitPack();
      std::memcpy(header->GetPackPointer(), in.data() + used, IGTL_HEADER_SIZE);
      header->Unpack();
      const std::size_t whole = IGTL_HEADER_SIZE + static_cast<std::size_t>(header->GetBodySizeToRead());
      if (whole > kMaxMessageBytes) return;  // not OpenIGTLink: reconnect and resynchronise
      if (in.size() - used < whole) break;
      if (!handle(in.data() + used, whole)) return;
      used += whole;
    }
    in.erase(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(used));
  }
}

// One whole message; false when it is not OpenIGTLink at all.
bool IgtlPoseReceiver::handle(const std::uint8_t* message, std::size_t size) {
  igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
  header->InitPack();
  std::memcpy(header->GetPackPointer(), message, IGTL_HEADER_SIZE);
  if (!(header->Unpack() & igtl::MessageHeader::UNPACK_HEADER)) return false;
  if (std::string(header->GetDeviceType()) != "TRANSFORM" || address_.name != header->GetDeviceName()) return true;
  igtl::TransformMessage::Pointer transform = igtl::TransformMessage::New();
  transform->SetMessageHeader(header);
  transform->AllocatePack();
  std::memcpy(transform->GetPackBodyPointer(), message + IGTL_HEADER_SIZE, size - IGTL_HEADER_SIZE);
  if (!(transform->Unpack(1) & igtl::MessageHeader::UNPACK_BODY)) return true;  // a failed CRC: this pose only
  igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
  transform->GetTimeStamp(stamp);
  TrackerTransform pose;
  pose.received_unix_us = unixNow_us();
  const double stamped_s = stamp->GetTimeStamp();
  pose.stamp_unix_us = stamped_s > 0.0 ? static_cast<std::uint64_t>(stamped_s * 1e6 + 0.5) : pose.received_unix_us;
  pose.matrix = matrixOf(transform);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counts_.poses;
  }
  on_pose_(pose);
  return true;
}

}  // namespace flexnav
