#pragma once
// An OpenIGTLink server for 3D Slicer and other clients: listens on one address (loopback unless
// told otherwise), takes clients as they come and go, and sends each the newest published state.
// A client that reads slower than states come gets the newest one whenever its socket takes more:
// it is never queued a backlog, so per client the server holds at most the state being sent and
// the next. Clients may ask for TDATA (STT_TDATA / STP_TDATA) and STATUS (GET_STATUS). The held
// messages (fixed transforms) and the status go to every new client and again every second.
// A client's requests are checked before they are read (io/igtl/igtl_message_reader.h): a
// malformed one drops that client, one with a bad CRC is passed over. At most 16 clients; one
// that neither sends nor takes a byte for `idle_timeout_s` is dropped. Each accept, refusal and
// drop is one log line naming the client (IP:PORT) and why (a client that leaves is not).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/igtl/igtl_message_reader.h"
#include "io/igtl/igtl_messages.h"
#include "io/igtl/igtl_peer.h"

namespace flexnav {

struct IgtlServerSettings {
  std::string bind_address = "127.0.0.1";  // an IPv4 address; 0.0.0.0: every interface
  int port = 18944;                        // 0: a free one (port() tells which)
  double max_rate_hz = 60.0;               // per client; 0: every published state
  // Ten of the held messages' 1 s periods: a client that reads gets bytes every second, one that
  // neither reads nor sends stops taking them once its socket's buffers are full.
  double idle_timeout_s = 10.0;  // 0: never
  IgtlLog log;  // a line per accept, refusal and drop (empty: stderr); called with the server's lock held
};

/// What the server reads from a client: STT_TDATA, STP_TDATA and GET_STATUS kept, other requests
/// of at most 64 KiB passed over.
IgtlReadRules igtlRequestRules();

/// One state as sent: the stream every client gets, and the TDATA for those that asked.
struct IgtlState {
  IgtlBytes stream;
  IgtlBytes tdata;
  std::chrono::steady_clock::time_point received;  // when its frame arrived, for latencies
  std::uint64_t unix_us = 0;                       // its messages' header time
};

struct IgtlServerCounts {
  std::uint64_t clients_accepted = 0;
  std::uint64_t clients_now = 0;
  std::uint64_t clients_refused = 0;    // with 16 clients already
  std::uint64_t clients_timed_out = 0;  // idle for idle_timeout_s
  std::uint64_t clients_lost = 0;       // a socket error (reset) on reading or sending
  IgtlDropCounts drops;                 // clients' bad requests (a bad header or size drops that client)
  std::uint64_t states_published = 0;
  std::uint64_t states_sent = 0;        // summed over clients: states whose last byte went out
  std::uint64_t states_superseded = 0;  // summed over clients: replaced by a newer one before sending began
  std::uint64_t tdata_clients = 0;      // clients now receiving TDATA
  std::size_t pending_bytes_max = 0;    // the most bytes held for one client at any time
};

/// Where one state's time went on its way to one client, microseconds: its frame's arrival to
/// its publishing (the pipeline), publishing to its first byte handed to the socket (the wait:
/// for the rate limit's slot, or for the send before it), first to last byte (the send).
struct IgtlStateTiming {
  std::chrono::steady_clock::time_point received;  // when its frame arrived (IgtlState::received)
  std::uint64_t unix_us = 0;  // the state's header time (IgtlState::unix_us): which state it was, as a client sees it
  double pipeline_us = 0.0, wait_us = 0.0, send_us = 0.0;
  double total_us() const { return pipeline_us + wait_us + send_us; }
};

/// The timings of the states one client got since the last IgtlServer::takeTimings.
struct IgtlClientTimings {
  std::uint64_t client = 0;  // 1 for the first client accepted, 2 for the next, ...
  std::string peer;          // "IP:PORT"
  std::vector<IgtlStateTiming> states;
};

class IgtlServer {
 public:
  /// Listens at once; throws std::runtime_error "cannot listen on ADDRESS:PORT: reason".
  explicit IgtlServer(IgtlServerSettings settings);
  ~IgtlServer();  // closes every client
  IgtlServer(const IgtlServer&) = delete;
  IgtlServer& operator=(const IgtlServer&) = delete;

  int port() const { return port_; }
  /// The newest state: replaces any a client has not begun to receive. Thread-safe.
  void publish(std::shared_ptr<const IgtlState> state);
  /// Messages every client gets on connecting and every second (fixed transforms, the status).
  void setHeld(IgtlBytes held);
  IgtlServerCounts counts() const;
  /// Per client (those gone since the last call too): the timing of each state whose last byte
  /// was handed to its socket since the last call.
  std::vector<IgtlClientTimings> takeTimings();

 private:
  struct Client;
  // All but run() with mutex_ held.
  void run();
  void acceptClients();
  bool serviceClient(Client& client, bool readable, std::chrono::steady_clock::time_point now);
  void endClient(Client& client);
  bool readRequests(Client& client);
  bool writePending(Client& client);
  bool lost(Client& client);
  bool end(Client& client, std::string reason);
  void startNext(Client& client, std::chrono::steady_clock::time_point now);
  std::chrono::steady_clock::duration pollTimeout(std::chrono::steady_clock::time_point now) const;
  std::chrono::steady_clock::duration ratePeriod() const;  // max_rate_hz > 0

  IgtlServerSettings settings_;
  int listen_fd_ = -1, wake_read_ = -1, wake_write_ = -1;
  int port_ = 0;
  mutable std::mutex mutex_;                      // guards what follows
  std::vector<std::unique_ptr<Client>> clients_;  // added and removed by the server thread only
  std::shared_ptr<const IgtlState> newest_;
  std::chrono::steady_clock::time_point newest_published_;
  std::uint64_t newest_serial_ = 0;
  std::shared_ptr<const IgtlBytes> held_;
  std::uint64_t held_serial_ = 0;
  IgtlServerCounts counts_;
  IgtlDropCounts gone_drops_;  // of the clients already ended
  std::vector<IgtlClientTimings> gone_timings_;  // of the clients already ended, not yet taken
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace flexnav
