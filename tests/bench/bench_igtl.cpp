// Throughput and latency of the OpenIGTLink server on the live path: the virtual microcontroller
// (a thread writing the wire protocol to a real pseudo-terminal) -> the stream processor (a shape
// per frame) -> OpenIGTLink messages -> the server -> one client made with the OpenIGTLink library
// reading on loopback. Prints, per run, the frames, shapes and states sent, the client's backlog,
// and p50 / p99 latency from a frame's arrival to its state's last byte sent, split into the
// shape (arrival -> state taken), the packing and the server (published -> sent).
//   flexnav_bench_igtl [--sensors 32] [--rate 100] [--seconds 10]   one run
//   flexnav_bench_igtl --sweep [--sensors 64]                       rates 100 .. 1600 Hz, 5 s each
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "core/common/instrument.h"
#include "core/common/percentile.h"
#include "io/sim/virtual_device.h"
#include "io/igtl/igtl_server.h"
#include "io/igtl/igtl_shape_state.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/stream_processor.h"
#include "tests/io/igtl/igtl_test_client.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  int sensors = 32;
  double rate_hz = 100.0;
  double seconds = 10.0;
  bool sweep = false;
};

struct Run {
  std::uint64_t frames = 0, shapes = 0, published = 0, sent = 0, received = 0, superseded = 0;
  std::vector<double> total_us, shape_us, pack_us, server_us;
};

double us(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

// The demo colonoscope's geometry with `sensors` sensors 50 mm apart.
flexnav::ChainShapeSetup setupFor(int sensors) {
  flexnav::ChainShapeSetup setup = flexnav::readChainShapeSetup(std::string(FLEXNAV_SOURCE_DIR) + "/resources/instruments/demo_colonoscope.json", "");
  auto& list = setup.instrument.sensors;
  while (static_cast<int>(list.size()) < sensors) {
    flexnav::SensorMount next = list.back();
    next.id = list.back().id + 1;
    next.arc_mm = list.back().arc_mm + 50.0;
    list.push_back(next);
  }
  list.resize(sensors);
  setup.instrument.length_mm = std::max(setup.instrument.length_mm, list.back().arc_mm + 50.0);
  setup.settings.cradle_s = 0.0;  // the virtual device rocks from its first sample
  setup.settings.every_s = 0.0;
  return setup;
}

Run runOnce(const Options& o) {
  const std::string link = (std::filesystem::temp_directory_path() / ("flexnav_bench_igtl_" + std::to_string(::getpid()))).string();
  std::thread device([&] {
    flexnav::VirtualDeviceSettings s;
    s.sensors = o.sensors;
    s.rate_hz = o.rate_hz;
    s.seconds = o.seconds;
    s.link_path = link;
    s.mems = flexnav::MemsSpec::idealQuantised();
    std::ostringstream line;
    flexnav::runVirtualDevice(s, line);
  });
  if (!flexnav::waitForDevice(link, 5.0)) {
    device.join();
    std::fprintf(stderr, "flexnav_bench_igtl: the virtual device's link %s did not appear\n", link.c_str());
    std::exit(1);
  }
  flexnav::IgtlServerSettings server_settings;
  server_settings.port = 0;
  server_settings.max_rate_hz = 0.0;
  flexnav::IgtlServer server(server_settings);
  Run run;
  std::atomic<bool> reading{true};
  std::atomic<std::uint64_t> received{0};
  std::thread client([&] {
    flexnav::testing::IgtlTestClient c(server.port(), 2000);
    try {
      while (reading)
        if (c.next().type == "POLYDATA") ++received;  // one per state
    } catch (const std::exception&) {
    }
  });
  flexnav::StreamProcessorSettings settings;
  settings.device = link;
  settings.setup = setupFor(o.sensors);
  settings.reconnect = false;
  const std::vector<double> arcs = settings.setup.instrument.sensorArcs_mm();
  flexnav::StreamProcessor processor(settings);
  while (processor.counts().running || processor.hasNewState()) {
    auto state = processor.takeNewest(0.05);
    if (!state) continue;
    const Clock::time_point taken = Clock::now();
    auto packed = std::make_shared<const flexnav::IgtlState>(flexnav::igtlStateOfShape(
        state->shape, state->quality, arcs, state->received_unix_us, state->received, server.counts().tdata_clients > 0));
    const Clock::time_point published = Clock::now();
    server.publish(packed);
    ++run.published;
    run.shape_us.push_back(us(taken - state->received));
    run.pack_us.push_back(us(published - taken));
    run.server_us.push_back(-us(published - state->received));  // completed below with the total
  }
  device.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  reading = false;
  client.join();
  run.total_us = server.takeLatencies_us();
  const flexnav::IgtlServerCounts counts = server.counts();
  const flexnav::StreamProcessorCounts processed = processor.counts();
  run.frames = processed.stats.frames;
  run.shapes = processed.shapes;
  run.sent = counts.states_sent;
  run.superseded = counts.states_superseded;
  run.received = received;
  // Per-state server time: total less arrival-to-publish, paired in order (every state is sent when the client keeps up).
  if (run.total_us.size() == run.server_us.size())
    for (std::size_t i = 0; i < run.total_us.size(); ++i) run.server_us[i] += run.total_us[i];
  else
    run.server_us.clear();
  std::filesystem::remove(link);
  return run;
}

void print(const Options& o, const Run& r) {
  std::printf("%2d sensors %5.0f Hz %4.0f s: frames %6llu shapes %6llu sent %6llu received %6llu superseded %5llu | "
              "latency p50 %6.0f p99 %6.0f us (shape p50 %5.0f p99 %5.0f, pack p50 %4.0f p99 %4.0f, server p50 %4.0f p99 %4.0f)\n",
              o.sensors, o.rate_hz, o.seconds, static_cast<unsigned long long>(r.frames), static_cast<unsigned long long>(r.shapes),
              static_cast<unsigned long long>(r.sent), static_cast<unsigned long long>(r.received),
              static_cast<unsigned long long>(r.superseded), flexnav::percentile(r.total_us, 0.5), flexnav::percentile(r.total_us, 0.99),
              flexnav::percentile(r.shape_us, 0.5), flexnav::percentile(r.shape_us, 0.99), flexnav::percentile(r.pack_us, 0.5), flexnav::percentile(r.pack_us, 0.99),
              flexnav::percentile(r.server_us, 0.5), flexnav::percentile(r.server_us, 0.99));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sweep") o.sweep = true;
    else if (a == "--sensors" && i + 1 < argc) o.sensors = std::atoi(argv[++i]);
    else if (a == "--rate" && i + 1 < argc) o.rate_hz = std::atof(argv[++i]);
    else if (a == "--seconds" && i + 1 < argc) o.seconds = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: flexnav_bench_igtl [--sensors N] [--rate HZ] [--seconds S] [--sweep]\n");
      return 2;
    }
  }
  if (o.sensors < 2 || o.sensors > 64) {
    std::fprintf(stderr, "flexnav_bench_igtl: --sensors is 2 to 64\n");
    return 2;
  }
  if (!o.sweep) {
    print(o, runOnce(o));
    return 0;
  }
  for (double rate : {100.0, 200.0, 400.0, 800.0, 1600.0}) {
    Options step = o;
    step.rate_hz = rate;
    step.seconds = 5.0;
    print(step, runOnce(step));
  }
  return 0;
}
