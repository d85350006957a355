#pragma once
// Where the time of the states sent to each OpenIGTLink client went (IgtlStateTiming,
// io/igtl/igtl_server.h), gathered client by client for serve-igtl's lines and JSON: the pipeline
// (a frame's arrival to its state published), the wait (for the rate limit's slot, or the send
// before it), the send, and their sum. A user tells the pipeline's latency from the limiter's.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "io/igtl/igtl_server.h"

namespace flexnav {

/// Microseconds; all 0 for no values.
struct LatencySpread {
  double p50_us = 0.0, p99_us = 0.0, max_us = 0.0;
};
LatencySpread spreadOf(const std::vector<double>& values_us);

/// One client's figures over some of the states it got.
struct IgtlClientLatency {
  std::uint64_t client = 0;  // IgtlClientTimings::client
  std::string peer;          // IP:PORT
  std::size_t states = 0;
  LatencySpread pipeline, wait, send, total;
};

/// The timings taken from a server (IgtlServer::takeTimings), kept per client in the order clients
/// came, 12 bytes a state (a run of hours at 200 Hz stays within tens of MB).
class IgtlClientLatencies {
 public:
  void add(const std::vector<IgtlClientTimings>& taken);
  /// Per client, over every state added.
  std::vector<IgtlClientLatency> overall() const;
  /// Per client that got a state since the last call, over those states only (a progress line's).
  std::vector<IgtlClientLatency> sinceLastCall();
  /// Over every state of every client: the pipeline and the total.
  LatencySpread pipeline() const;
  LatencySpread total() const;

 private:
  struct Client {
    std::uint64_t client = 0;
    std::string peer;
    std::vector<float> pipeline_us, wait_us, send_us;  // per state
    std::size_t told = 0;                              // the states already in a sinceLastCall
  };
  static IgtlClientLatency latencyOf(const Client& c, std::size_t from);

  std::vector<Client> clients_;
};

}  // namespace flexnav
