#include "io/igtl/igtl_server.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "io/files/text_format.h"

namespace flexnav {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxClients = 16;
constexpr std::uint64_t kMaxOtherRequestBytes = 1 << 16;  // clients send requests only: more is not a client of ours
constexpr std::size_t kMaxReadPerTurn = 1 << 16;           // a client that floods requests leaves time to the others
constexpr auto kHeldEvery = std::chrono::seconds(1);
// States' timings held per client until taken (takeTimings): a server whose timings nobody takes
// (a simulated tracker's) holds at most this many, 2.6 MB a client; serve-igtl takes them every second.
constexpr std::size_t kTimingsHeld = 1 << 16;

double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

int listeningSocket(const std::string& address, int port, int& bound_port) {
  const std::string where = address + ":" + std::to_string(port);
  sockaddr_in in{};
  in.sin_family = AF_INET;
  in.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, address.c_str(), &in.sin_addr) != 1)
    throw std::runtime_error("cannot listen on " + where + ": not an IPv4 address");
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  const int yes = 1;
  if (fd < 0 || ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes) != 0 ||
      ::bind(fd, reinterpret_cast<sockaddr*>(&in), sizeof in) != 0 || ::listen(fd, 8) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot listen on " + where + ": " + reason);
  }
  socklen_t length = sizeof in;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&in), &length);
  bound_port = ntohs(in.sin_port);
  return fd;
}

}  // namespace

IgtlReadRules igtlRequestRules() {
  IgtlReadRules rules;
  rules.keep = [](const IgtlHeader& header) {
    return header.type == "STT_TDATA" || header.type == "STP_TDATA" || header.type == "GET_STATUS";
  };
  rules.other_max_bytes = kMaxOtherRequestBytes;
  return rules;
}

struct IgtlServer::Client {
  int fd = -1;
  std::string peer;  // "OpenIGTLink client IP:PORT", for the log
  IgtlClientTimings timings;
  IgtlMessageReader requests{igtlRequestRules()};
  Clock::time_point last_progress;  // when a byte last came from it or went to it
  bool served = true;               // false: ended, closed by the server thread
  std::string end_reason;           // why the server ended it, for the log; empty when the client left
  IgtlBytes out;  // the messages being sent now
  std::size_t sent = 0;
  bool out_is_state = false;
  Clock::time_point out_received, out_published, out_started;  // of the state being sent
  std::uint64_t out_unix_us = 0;
  std::uint64_t state_serial = 0;  // the newest state this client has begun to receive
  Clock::time_point last_state_start{};
  Clock::time_point held_due{};
  std::uint64_t held_serial = 0;
  bool tdata = false;
  ~Client() {
    if (fd >= 0) ::close(fd);
  }
  bool sending() const { return sent < out.size(); }
};

IgtlServer::IgtlServer(IgtlServerSettings settings) : settings_(std::move(settings)) {
  listen_fd_ = listeningSocket(settings_.bind_address, settings_.port, port_);
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_NONBLOCK | O_CLOEXEC) != 0) {
    ::close(listen_fd_);
    throw std::runtime_error(std::string("cannot start the OpenIGTLink server: ") + std::strerror(errno));
  }
  wake_read_ = pipe_fds[0];
  wake_write_ = pipe_fds[1];
  thread_ = std::thread([this] { run(); });
}

IgtlServer::~IgtlServer() {
  stop_ = true;
  const char byte = 0;
  [[maybe_unused]] const auto ignored = ::write(wake_write_, &byte, 1);
  if (thread_.joinable()) thread_.join();
  clients_.clear();
  ::close(listen_fd_);
  ::close(wake_read_);
  ::close(wake_write_);
}

void IgtlServer::publish(std::shared_ptr<const IgtlState> state) {
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    newest_ = std::move(state);
    newest_published_ = Clock::now();
    ++newest_serial_;
    ++counts_.states_published;
    // Sent from here to clients that are free: no hand-over to the server thread, whose turn on
    // a busy CPU may come milliseconds later. What a full socket leaves is the server thread's.
    for (const auto& client : clients_) {
      if (client->served) writePending(*client);
      wake = wake || !client->served || client->sending() || client->state_serial < newest_serial_;
    }
  }
  // The server thread is woken only for what is left to it (a full socket, a failed client, a
  // state the rate limit holds back until its poll times out): waking it for nothing would make
  // it hold the lock when the next state comes.
  if (!wake) return;
  const char byte = 0;
  [[maybe_unused]] const auto ignored = ::write(wake_write_, &byte, 1);  // a full pipe is already a wake-up
}

void IgtlServer::setHeld(IgtlBytes held) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    held_ = std::make_shared<const IgtlBytes>(std::move(held));
    ++held_serial_;
  }
  const char byte = 0;  // sent now, not at the next second: a status that changed is news
  [[maybe_unused]] const auto ignored = ::write(wake_write_, &byte, 1);
}

IgtlServerCounts IgtlServer::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

std::vector<IgtlClientTimings> IgtlServer::takeTimings() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<IgtlClientTimings> taken;
  taken.swap(gone_timings_);
  for (const auto& client : clients_) {
    taken.push_back({client->timings.client, client->timings.peer, {}});
    taken.back().states.swap(client->timings.states);
  }
  return taken;
}

void IgtlServer::run() {
  std::vector<pollfd> fds;
  while (!stop_) {
    Clock::duration timeout;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      fds.assign({{listen_fd_, POLLIN, 0}, {wake_read_, POLLIN, 0}});
      for (const auto& client : clients_)
        fds.push_back({client->fd, static_cast<short>(POLLIN | (client->sending() ? POLLOUT : 0)), 0});
      timeout = pollTimeout(Clock::now());
    }
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
    const timespec wait{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    if (::ppoll(fds.data(), fds.size(), &wait, nullptr) < 0 && errno != EINTR) break;
    if (fds[1].revents & POLLIN) {
      char drain[256];
      while (::read(wake_read_, drain, sizeof drain) > 0) {
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t polled = fds.size() - 2;  // clients are added and removed only here
    if (fds[0].revents & POLLIN) acceptClients();  // served at once: the newest state and the held ones
    std::vector<std::unique_ptr<Client>> kept;
    const Clock::time_point now = Clock::now();
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      const short events = i < polled ? fds[i + 2].revents : 0;
      if (serviceClient(*clients_[i], events & (POLLIN | POLLHUP | POLLERR), now))
        kept.push_back(std::move(clients_[i]));
      else
        endClient(*clients_[i]);
    }
    clients_.swap(kept);
    counts_.clients_now = clients_.size();
    counts_.drops = gone_drops_;
    for (const auto& client : clients_) counts_.drops = counts_.drops + client->requests.drops();
    counts_.tdata_clients = std::count_if(clients_.begin(), clients_.end(), [](const auto& c) { return c->tdata; });
  }
}

void IgtlServer::acceptClients() {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    const std::string address = peerOf(fd);
    const std::string peer = "OpenIGTLink client " + address;
    if (clients_.size() >= kMaxClients) {
      ++counts_.clients_refused;
      logIgtl(settings_.log, formatted("%s: refused (%zu clients already)", peer.c_str(), kMaxClients));
      ::close(fd);
      continue;
    }
    const int yes = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);  // a pose is late once it waits for the next
    ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &yes, sizeof yes);  // notice clients that vanished
    auto client = std::make_unique<Client>();
    client->fd = fd;
    client->peer = peer;
    client->timings.client = counts_.clients_accepted + 1;
    client->timings.peer = address;
    client->last_progress = Clock::now();
    client->state_serial = newest_serial_ > 0 ? newest_serial_ - 1 : 0;  // the newest state at once
    ++counts_.clients_accepted;
    clients_.push_back(std::move(client));
    logIgtl(settings_.log, formatted("%s: accepted (%zu of %zu clients)", peer.c_str(), clients_.size(), kMaxClients));
  }
}

bool IgtlServer::serviceClient(Client& client, bool readable, Clock::time_point now) {
  if (client.served && readable) readRequests(client);
  if (client.served) writePending(client);
  const auto idle = std::chrono::duration<double>(settings_.idle_timeout_s);
  if (client.served && settings_.idle_timeout_s > 0.0 && now - client.last_progress > idle) {
    ++counts_.clients_timed_out;
    end(client, formatted("dropped: idle for %.1f s (nothing read from it or sent to it)", settings_.idle_timeout_s));
  }
  return client.served;
}

void IgtlServer::endClient(Client& client) {
  if (!client.end_reason.empty()) logIgtl(settings_.log, client.peer + ": " + client.end_reason);
  gone_drops_ = gone_drops_ + client.requests.drops();
  if (!client.timings.states.empty()) gone_timings_.push_back(std::move(client.timings));
}

// What the client sent, at most kMaxReadPerTurn bytes of it; false when it is to be ended.
bool IgtlServer::readRequests(Client& client) {
  std::uint8_t buffer[4096];
  std::vector<IgtlPeerMessage> requests;
  for (std::size_t taken = 0; taken < kMaxReadPerTurn;) {
    const ssize_t got = ::recv(client.fd, buffer, sizeof buffer, 0);
    if (got == 0) return end(client, "");  // it left: not worth a line
    if (got < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      if (errno == EINTR) continue;
      return lost(client);
    }
    client.last_progress = Clock::now();
    taken += static_cast<std::size_t>(got);
    client.requests.feed(buffer, static_cast<std::size_t>(got), requests);
    if (client.requests.failed()) return end(client, "dropped: " + client.requests.error());
  }
  for (const IgtlPeerMessage& request : requests) {
    const std::string& type = request.header.type;
    if (type == "STT_TDATA") client.tdata = true;
    if (type == "STP_TDATA") client.tdata = false;
    if (type == "GET_STATUS") client.held_due = {};
  }
  return true;
}

bool IgtlServer::lost(Client& client) {
  ++counts_.clients_lost;
  return end(client, "connection lost: " + std::string(std::strerror(errno)));
}

bool IgtlServer::end(Client& client, std::string reason) {
  client.served = false;
  client.end_reason = std::move(reason);
  return false;
}

bool IgtlServer::writePending(Client& client) {
  for (;;) {
    if (!client.sending()) startNext(client, Clock::now());
    if (!client.sending()) return true;
    const ssize_t sent = ::send(client.fd, client.out.data() + client.sent, client.out.size() - client.sent, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
      if (errno == EINTR) continue;
      return lost(client);
    }
    client.sent += static_cast<std::size_t>(sent);
    if (sent > 0) client.last_progress = Clock::now();
    if (!client.sending() && client.out_is_state) {
      ++counts_.states_sent;
      if (client.timings.states.size() < kTimingsHeld)
        client.timings.states.push_back({client.out_received, client.out_unix_us,
                                         microseconds(client.out_published - client.out_received),
                                         microseconds(client.out_started - client.out_published),
                                         microseconds(Clock::now() - client.out_started)});
    }
  }
}

// What the client gets next once the last send is done: the held messages when due, else the
// newest state when there is one it has not had and the rate allows it.
void IgtlServer::startNext(Client& client, Clock::time_point now) {
  client.out.clear();
  client.sent = 0;
  client.out_is_state = false;
  if (held_ && (now >= client.held_due || client.held_serial != held_serial_)) {
    client.out = *held_;
    client.held_due = now + kHeldEvery;
    client.held_serial = held_serial_;
  } else if (newest_ && newest_serial_ > client.state_serial &&
             (settings_.max_rate_hz <= 0.0 || now - client.last_state_start >= ratePeriod())) {
    counts_.states_superseded += newest_serial_ - client.state_serial - 1;
    client.state_serial = newest_serial_;
    client.last_state_start = now;
    client.out = newest_->stream;
    if (client.tdata) client.out.insert(client.out.end(), newest_->tdata.begin(), newest_->tdata.end());
    client.out_is_state = true;
    client.out_received = newest_->received;
    client.out_published = newest_published_;
    client.out_unix_us = newest_->unix_us;
    client.out_started = now;
  }
  counts_.pending_bytes_max = std::max(counts_.pending_bytes_max, client.out.size());
}

// Until the first thing due (to the nanosecond: a rate slot woken a millisecond late is a
// millisecond more of wait for the client), at most a second.
Clock::duration IgtlServer::pollTimeout(Clock::time_point now) const {
  Clock::time_point wake = now + kHeldEvery;
  for (const auto& client : clients_) {
    if (settings_.idle_timeout_s > 0.0)
      wake = std::min(wake, client->last_progress + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(settings_.idle_timeout_s)));
    if (client->sending()) continue;  // POLLOUT wakes it
    if (held_) wake = std::min(wake, client->held_due);
    if (newest_ && newest_serial_ > client->state_serial && settings_.max_rate_hz > 0.0)
      wake = std::min(wake, client->last_state_start + ratePeriod());
  }
  return std::clamp<Clock::duration>(wake - now, Clock::duration::zero(), kHeldEvery);
}

Clock::duration IgtlServer::ratePeriod() const {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / settings_.max_rate_hz));
}

}  // namespace flexnav
