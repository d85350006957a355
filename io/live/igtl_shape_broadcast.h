#pragma once
// The live shape to OpenIGTLink clients (serve-igtl): each new shape of a StreamProcessor
// (io/live/stream_processor.h) published to an IgtlServer (io/igtl/igtl_server.h) on the
// processor's own thread, with no hand-over to another that a busy CPU may wake late, stamped with
// its frame's device time as Unix time; the fixed transforms and the stream's health (STATUS
// `FlexNav`, io/live/stream_health.h) held for every new client, sent again every second and at
// once when the health changes. Here because it needs both: io/live sits above io/igtl.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/files/transform_json.h"
#include "io/igtl/igtl_client_latency.h"
#include "io/igtl/igtl_server.h"
#include "io/live/base_feed_report.h"
#include "io/live/stream_health.h"
#include "io/live/stream_processor.h"

namespace flexnav {

struct IgtlShapeBroadcastSettings {
  StreamProcessorSettings processor;  // every_s 0 (every frame) suits it: the server sends the newest
  IgtlServerSettings server;
  NamedTransforms held;  // fixed transforms by OpenIGTLink name (ModelToTracker, say)
  double seconds = 0.0;  // stop after this long; 0: at the stream's end
};

/// Once a second and while the stream ends: what a progress line tells.
struct IgtlShapeBroadcastProgress {
  double elapsed_s = 0.0;
  std::uint64_t frames = 0, clients_now = 0, states_sent = 0;
  std::vector<IgtlClientLatency> clients;  // each client that got states since the last line, over those
};

/// The totals once the broadcast ended.
struct IgtlShapeBroadcastSummary {
  int port = 0;
  std::uint64_t shapes = 0;  // states taken from the processor and published
  StreamProcessorCounts stream;
  IgtlServerCounts server;
  double latency_p50_us = 0.0, latency_p99_us = 0.0;    // frame arrival to a state's last byte sent, every client's
  double pipeline_p50_us = 0.0, pipeline_p99_us = 0.0;  // frame arrival to its state published, of the states sent
  std::vector<IgtlClientLatency> clients;                // each client's, over every state it got
};

struct IgtlShapeBroadcastEvents {
  std::function<void(const IgtlShapeBroadcastProgress&)> each_second;
  std::function<void(const std::string&)> base_line;  // the tracked base stopped or came again (BaseFeedWatch)
  // Each state's timing as taken from the server (every second and at the end), for whoever
  // pairs them with what a client saw (flexnav_bench_igtl).
  std::function<void(const std::vector<IgtlClientTimings>&)> timings;
};

/// The device clock as Unix time: the first frame's arrival less its stream time, plus each
/// frame's stream time, so that the header times keep the device's spacing.
class DeviceUnixTime {
 public:
  std::uint64_t unix_us(std::uint64_t received_unix_us, double t_s);

 private:
  std::optional<std::int64_t> origin_us_;
};

class IgtlShapeBroadcast {
 public:
  /// Listens, then opens the device: a port in use, a bad address or a bad device throws here,
  /// before anything is served. Throws std::invalid_argument for a held name OpenIGTLink refuses.
  explicit IgtlShapeBroadcast(IgtlShapeBroadcastSettings settings);
  IgtlShapeBroadcast(const IgtlShapeBroadcast&) = delete;
  IgtlShapeBroadcast& operator=(const IgtlShapeBroadcast&) = delete;

  int port() const { return server_.port(); }
  /// Serves until the stream ended and its last shape went out, `seconds` passed or `stop` is
  /// set; then lets clients take the last state (0.2 s) and stops the processor. Throws
  /// std::runtime_error with the processor's error if its thread failed.
  IgtlShapeBroadcastSummary run(const std::atomic<bool>& stop, const IgtlShapeBroadcastEvents& events = {});

 private:
  void publish(const LiveState& state);  // on the processor's thread
  void holdHealth(const StreamProcessorCounts& counts, bool every_second);
  IgtlBytes heldMessages(const StreamHealth& health) const;
  void takeLatencies(const IgtlShapeBroadcastEvents& events);
  IgtlShapeBroadcastSummary summary();

  NamedTransforms held_;
  double seconds_;
  std::vector<double> sensor_arcs_mm_;
  BaseFeedWatch base_watch_;
  bool watch_base_;
  IgtlServer server_;
  DeviceUnixTime device_time_;  // the processor's thread's
  std::atomic<bool> serving_{false};  // while run() serves: the processor's states before and after are not sent
  std::atomic<std::uint64_t> shapes_{0};
  StreamProcessor processor_;  // after what its thread uses, and the server: it is opened once the port is ours
  IgtlClientLatencies latencies_;
  std::optional<StreamCondition> told_;  // the condition the held STATUS tells
  std::chrono::steady_clock::time_point next_held_;
};

}  // namespace flexnav
