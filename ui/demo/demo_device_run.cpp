#include "ui/demo/demo_device_run.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "io/sim/simulated_stream.h"
#include "io/igtl/igtl_server.h"

namespace flexnav {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kTrackerRate_hz = 50.0;  // as optical trackers deliver through PlusServer

// The live state of the frame at a truth time (a newer frame may have superseded it: then none).
std::optional<TimedShape> liveAtTruth(const LiveState& state, const std::vector<TruthCentreline>& truth,
                                      double half_period_s) {
  for (const TruthCentreline& t : truth)
    if (std::abs(t.t_s - state.t_s) < half_period_s) return TimedShape{t.t_s, state.shape, state.depth_mm, {}, state.quality};
  return std::nullopt;
}

}  // namespace

std::string demoDeviceLink(const std::string& what) {
  return (std::filesystem::temp_directory_path() / ("flexnav_demo_" + what + "_" + std::to_string(::getpid()) + ".tty")).string();
}

void waitForDevice(const std::string& link) {
  for (int i = 0; i < 500 && !std::filesystem::exists(link); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

DeviceRunResult runThroughDevice(const SimulationResult& result, const SimulationSettings& settings, ChainShapeSetup setup,
                                 const DeviceRunSettings& run_settings) {
  IgtlServerSettings tracker_settings;
  tracker_settings.port = 0;
  tracker_settings.max_rate_hz = 0.0;
  IgtlServer tracker(tracker_settings);
  const std::string link = demoDeviceLink("procedure");
  // When each frame went out, by sequence number (the lag stays far below 65536 frames): noted
  // just before its bytes are written, since the reader may take them before the writer returns.
  std::vector<std::atomic<std::int64_t>> written(65536);
  VirtualDeviceSettings device;
  streamSimulation(device, result, setup.instrument.sensors.size(), settings);
  device.speed = run_settings.speed;
  device.link_path = link;
  const auto send_base = simulatedTracker(tracker, result, settings.rate_hz, kTrackerRate_hz, run_settings.model_to_tracker);
  device.on_frame_due = [&](std::uint64_t index) {
    send_base(index);
    written[index % written.size()] = Clock::now().time_since_epoch().count();
  };
  DeviceRunResult run;
  std::thread microcontroller([&] {
    std::ostringstream path_line;
    run.sent = runVirtualDevice(device, path_line);
  });
  waitForDevice(link);
  StreamProcessorSettings live;
  live.device = link;
  live.setup = std::move(setup);
  live.setup.settings.every_s = 0.0;  // the live view: every frame
  live.reconnect = false;
  live.record_path = run_settings.record_path;
  live.record_shapes_to_model = run_settings.record_shapes_to_model;
  live.base_address = "127.0.0.1:" + std::to_string(tracker.port()) + ":BaseToTracker";
  StreamProcessor processor(live);
  const double half_period_s = 0.5 / settings.rate_hz;
  while (processor.counts().running || processor.hasNewState()) {
    const std::optional<LiveState> state = processor.takeNewest(0.05);
    if (!state) continue;
    const Clock::duration since_written = Clock::now().time_since_epoch() - Clock::duration(written[state->sequence].load());
    run.latencies_ms.push_back(std::chrono::duration<double, std::milli>(since_written).count());
    if (auto shape = liveAtTruth(*state, result.centrelines, half_period_s)) run.live.push_back(std::move(*shape));
  }
  microcontroller.join();
  run.received = processor.counts();
  if (!run.received.error.empty()) throw std::runtime_error("the live path: " + run.received.error);
  return run;
}

}  // namespace flexnav
