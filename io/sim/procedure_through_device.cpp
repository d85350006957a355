#include "io/sim/procedure_through_device.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "io/igtl/igtl_server.h"
#include "io/sim/simulated_stream.h"
#include "io/sim/virtual_device_thread.h"

namespace flexnav {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kTrackerRate_hz = 50.0;  // as optical trackers deliver through PlusServer
constexpr double kLinkTimeout_s = 5.0;

// When each frame went out, by sequence number (the lag stays far below 65536 frames): noted
// just before its bytes are written, since the reader may take them before the writer returns.
class WrittenTimes {
 public:
  void note(std::uint64_t index) { times_[index % times_.size()] = Clock::now().time_since_epoch().count(); }
  double sinceWritten_ms(std::uint16_t sequence) const {
    const Clock::duration since = Clock::now().time_since_epoch() - Clock::duration(times_[sequence].load());
    return std::chrono::duration<double, std::milli>(since).count();
  }

 private:
  std::vector<std::atomic<std::int64_t>> times_ = std::vector<std::atomic<std::int64_t>>(65536);
};

IgtlServer simulatedTrackerServer() {
  IgtlServerSettings settings;
  settings.port = 0;
  settings.max_rate_hz = 0.0;
  return IgtlServer(settings);
}

StreamProcessorSettings liveSettings(const std::string& link, ChainShapeSetup setup, const DeviceRunSettings& run, int tracker_port) {
  StreamProcessorSettings live;
  live.device = link;
  live.setup = std::move(setup);
  live.setup.settings.every_s = 0.0;  // the live view: every frame
  live.reconnect = false;
  live.record_path = run.record_path;
  live.record_shapes_to_model = run.record_shapes_to_model;
  live.base_address = "127.0.0.1:" + std::to_string(tracker_port) + ":BaseToTracker";
  return live;
}

// The live state of the frame at a truth time (a newer frame may have superseded it: then none).
std::optional<TimedShape> liveAtTruth(const LiveState& state, const std::vector<TruthCentreline>& truth,
                                      double half_period_s) {
  for (const TruthCentreline& t : truth)
    if (std::abs(t.t_s - state.t_s) < half_period_s) return TimedShape{t.t_s, state.shape, state.depth_mm, {}, state.quality};
  return std::nullopt;
}

// Every state the processor hands out until the stream ends: its latency, and its shape at a truth time.
void takeLiveStates(StreamProcessor& processor, const std::vector<TruthCentreline>& truth, double rate_hz,
                    const WrittenTimes& written, DeviceRunResult& run) {
  const double half_period_s = 0.5 / rate_hz;
  while (processor.counts().running || processor.hasNewState()) {
    const std::optional<LiveState> state = processor.takeNewest(0.05);
    if (!state) continue;
    run.latencies_ms.push_back(written.sinceWritten_ms(state->sequence));
    if (auto shape = liveAtTruth(*state, truth, half_period_s)) run.live.push_back(std::move(*shape));
  }
}

}  // namespace

DeviceRunResult runThroughDevice(const SimulationResult& result, const SimulationSettings& settings, ChainShapeSetup setup,
                                 const DeviceRunSettings& run_settings) {
  IgtlServer tracker = simulatedTrackerServer();
  WrittenTimes written;
  VirtualDeviceSettings device;
  streamSimulation(device, result, setup.instrument.sensors.size(), settings);
  device.speed = run_settings.speed;
  device.link_path = uniqueDeviceLink("procedure");
  const auto send_base = simulatedTracker(tracker, result, settings.rate_hz, kTrackerRate_hz, run_settings.model_to_tracker);
  device.on_frame_due = [&](std::uint64_t index) {
    send_base(index);
    written.note(index);
  };
  VirtualDeviceThread microcontroller(device, kLinkTimeout_s);
  StreamProcessor processor(liveSettings(device.link_path, std::move(setup), run_settings, tracker.port()));
  DeviceRunResult run;
  takeLiveStates(processor, result.centrelines, settings.rate_hz, written, run);
  run.sent = microcontroller.finish();
  run.received = processor.counts();
  if (!run.received.error.empty()) throw std::runtime_error("the live path: " + run.received.error);
  return run;
}

}  // namespace flexnav
