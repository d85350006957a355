#include "io/live/igtl_shape_broadcast.h"

#include <memory>
#include <stdexcept>
#include <thread>

#include "io/igtl/igtl_messages.h"
#include "io/igtl/igtl_shape_state.h"
#include "io/transport/host_clock.h"

namespace flexnav {

namespace {

// How often the loop looks at the stream (its health, the end, a stop): the states go out on the
// processor's thread as they come, without waking this one.
constexpr auto kCheckEvery = std::chrono::milliseconds(50);
constexpr auto kLastStateGrace = std::chrono::milliseconds(200);  // clients take the last state and status

StreamProcessorSettings sendingTo(StreamProcessorSettings settings, std::function<void(LiveState&&)> on_state) {
  settings.on_state = std::move(on_state);
  return settings;
}

NamedTransforms checkedNames(NamedTransforms held) {
  for (const NamedTransform& t : held) checkIgtlName(t.name, "a held transform");
  return held;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::uint64_t DeviceUnixTime::unix_us(std::uint64_t received_unix_us, double t_s) {
  const auto stream_us = static_cast<std::int64_t>(t_s * 1e6);
  if (!origin_us_) origin_us_ = static_cast<std::int64_t>(received_unix_us) - stream_us;
  return static_cast<std::uint64_t>(*origin_us_ + stream_us);
}

IgtlShapeBroadcast::IgtlShapeBroadcast(IgtlShapeBroadcastSettings settings)
    : held_(checkedNames(std::move(settings.held))),
      seconds_(settings.seconds),
      sensor_arcs_mm_(settings.processor.setup.instrument.sensorArcs_mm()),
      base_watch_(settings.processor.base_address),
      watch_base_(!settings.processor.base_address.empty()),
      server_(settings.server),
      processor_(sendingTo(std::move(settings.processor), [this](LiveState&& state) { publish(state); })) {}

IgtlShapeBroadcastSummary IgtlShapeBroadcast::run(const std::atomic<bool>& stop, const IgtlShapeBroadcastEvents& events) {
  const auto start = std::chrono::steady_clock::now();
  next_held_ = start;
  for (;;) {
    const double elapsed_s = secondsSince(start);
    if (stop || (seconds_ > 0.0 && elapsed_s >= seconds_)) break;
    serving_ = true;
    const StreamProcessorCounts counts = processor_.counts();
    if (!counts.error.empty()) throw std::runtime_error(counts.error);
    if (watch_base_)
      if (auto line = base_watch_.check(counts.base, elapsed_s); line && events.base_line) events.base_line(*line);
    const bool second_due = std::chrono::steady_clock::now() >= next_held_ || !counts.running;
    holdHealth(counts, second_due);
    if (second_due) {
      takeLatencies(events);
      const IgtlServerCounts served = server_.counts();
      if (events.each_second)
        events.each_second({elapsed_s, counts.stats.frames, served.clients_now, served.states_sent, latencies_.sinceLastCall()});
    }
    if (!counts.running) break;  // the device ended and its last shape went out
    std::this_thread::sleep_for(kCheckEvery);
  }
  serving_ = false;
  std::this_thread::sleep_for(kLastStateGrace);
  processor_.stop();
  takeLatencies(events);
  return summary();
}

void IgtlShapeBroadcast::publish(const LiveState& state) {
  if (!serving_) return;
  ++shapes_;
  const std::uint64_t unix_us = device_time_.unix_us(state.received_unix_us, state.t_s);
  const bool tdata = server_.counts().tdata_clients > 0;
  server_.publish(std::make_shared<const IgtlState>(
      igtlStateOfShape(state.shape, state.quality, sensor_arcs_mm_, unix_us, state.received, tdata)));
}

// The held messages at once when the health changed, not at the next second; and every second.
void IgtlShapeBroadcast::holdHealth(const StreamProcessorCounts& counts, bool every_second) {
  const StreamHealth health = streamHealth(counts, std::chrono::steady_clock::now());
  if (health.condition != told_) server_.setHeld(heldMessages(health));
  told_ = health.condition;
  if (!every_second) return;
  server_.setHeld(heldMessages(health));
  next_held_ += std::chrono::seconds(1);
}

IgtlBytes IgtlShapeBroadcast::heldMessages(const StreamHealth& health) const {
  IgtlBytes bytes;
  const std::uint64_t now = unixNow_us();
  for (const NamedTransform& t : held_) appendTransform(bytes, t.name, t.matrix, now);
  appendStatus(bytes, "FlexNav", health.ready() ? IgtlStatusCode::kOk : IgtlStatusCode::kNotReady, health.text, now);
  return bytes;
}

void IgtlShapeBroadcast::takeLatencies(const IgtlShapeBroadcastEvents& events) {
  const std::vector<IgtlClientTimings> taken = server_.takeTimings();
  if (events.timings) events.timings(taken);
  latencies_.add(taken);
}

IgtlShapeBroadcastSummary IgtlShapeBroadcast::summary() {
  IgtlShapeBroadcastSummary s;
  s.port = server_.port();
  s.shapes = shapes_;
  s.stream = processor_.counts();
  s.server = server_.counts();
  const LatencySpread total = latencies_.total(), pipeline = latencies_.pipeline();
  s.latency_p50_us = total.p50_us;
  s.latency_p99_us = total.p99_us;
  s.pipeline_p50_us = pipeline.p50_us;
  s.pipeline_p99_us = pipeline.p99_us;
  s.clients = latencies_.overall();
  return s;
}

}  // namespace flexnav
