// Latency of the live path to an OpenIGTLink client, as serve-igtl runs it: the virtual
// microcontroller (a thread writing the wire protocol to a real pseudo-terminal) -> the stream
// processor (a shape per frame) -> the broadcast (io/live/igtl_shape_broadcast.h) -> the server ->
// a client made with the OpenIGTLink library in a process of its own (tests/bench/igtl_latency_client.h)
// on loopback. Per run one row: the frames, shapes, states sent and got, and p50 / p99 / max of
// each stage, microseconds: total (a frame's arrival to the client having its state's last
// message) = pipeline (arrival to the state published) + wait (for the send before it, or the
// rate limit's slot) + send (first to last byte handed to the socket) + deliver (to the client
// having it: its wake-up, then its reading of the state's messages, told apart in the last
// column). The send's end is when the sender runs again: the client it woke may run first, so
// send + deliver is the socket's part. Then a verdict line against the p99 target. The load
// average is told per run: the tail is the machine's as much as the code's.
//   flexnav_bench_igtl                       5 runs of 10 s at 32 sensors x 100 Hz (p99 <= 2 ms) and 64 x 200 Hz (<= 3 ms)
//   flexnav_bench_igtl --sensors 64 --rate 200 [--seconds 10] [--runs 5] [--target-ms 3] [--max-rate-hz 0]
//                      [--csv FILE]       every state's stages too, to look at the tail's states
//   flexnav_bench_igtl --sweep [--sensors 64]  one 5 s run at each of 100 .. 1600 Hz
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "io/igtl/igtl_client_latency.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/igtl_shape_broadcast.h"
#include "io/sim/virtual_device.h"
#include "tests/bench/igtl_latency_client.h"

namespace {

using flexnav::LatencySpread;
using flexnav::spreadOf;

struct Config {
  int sensors = 32;
  double rate_hz = 100.0;
  double seconds = 10.0;
  int runs = 5;
  double target_us = 2000.0;
  double max_rate_hz = 0.0;  // the server's limit per client; 0: every state, the pipeline alone
  std::string csv;           // if set, every state's stages of every run to this file
};

struct Run {
  double load = 0.0;  // the 1-minute load average as the run began
  std::uint64_t frames = 0, shapes = 0, sent = 0, got = 0;
  std::vector<double> arrival_s;                             // from the first state's arrival, per state the client got
  std::vector<double> total, pipeline, wait, send, deliver;  // us
  std::vector<double> read;  // of deliver, the client's reading from the state's first message to its last, us
};

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double load = 0.0;
  in >> load;
  return load;
}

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

flexnav::IgtlShapeBroadcastSettings broadcastSettings(const Config& c, const std::string& link) {
  flexnav::IgtlShapeBroadcastSettings settings;
  settings.processor.device = link;
  settings.processor.setup = setupFor(c.sensors);
  settings.processor.reconnect = false;
  settings.server.port = 0;
  settings.server.max_rate_hz = c.max_rate_hz;
  settings.server.log = [](const std::string&) {};
  return settings;
}

// Each state the client got, paired by its header time with where the server says its time went;
// but the first, sent on connecting (its wait is the connection's).
void addStages(Run& run, const flexnav::IgtlClientTimings& timings, const std::vector<flexnav::bench::ClientReceipt>& got) {
  std::map<std::uint64_t, flexnav::bench::ClientReceipt> receipts;
  for (const auto& r : got) receipts[r.unix_us] = r;
  for (std::size_t i = 1; i < timings.states.size(); ++i) {
    const flexnav::IgtlStateTiming& s = timings.states[i];
    const auto at = receipts.find(s.unix_us);
    if (at == receipts.end()) continue;
    run.arrival_s.push_back(std::chrono::duration<double>(s.received - timings.states.front().received).count());
    const auto arrival_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(s.received.time_since_epoch()).count();
    const double total = (at->second.received_ns - arrival_ns) / 1e3;
    run.read.push_back((at->second.received_ns - at->second.first_ns) / 1e3);
    run.total.push_back(total);
    run.pipeline.push_back(s.pipeline_us);
    run.wait.push_back(s.wait_us);
    run.send.push_back(s.send_us);
    run.deliver.push_back(total - s.total_us());
  }
}

Run runOnce(const Config& c, const std::string& self) {
  Run run;
  run.load = loadAverage();
  const std::string link = (std::filesystem::temp_directory_path() / ("flexnav_bench_igtl_" + std::to_string(::getpid()))).string();
  std::thread device([&] {
    flexnav::VirtualDeviceSettings s;
    s.sensors = c.sensors;
    s.rate_hz = c.rate_hz;
    s.seconds = c.seconds;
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
  auto broadcast = std::make_unique<flexnav::IgtlShapeBroadcast>(broadcastSettings(c, link));
  flexnav::bench::LatencyClientProcess client(self, broadcast->port());
  const std::atomic<bool> stop{false};
  std::vector<flexnav::IgtlClientTimings> timings;
  flexnav::IgtlShapeBroadcastEvents events;
  events.timings = [&](const std::vector<flexnav::IgtlClientTimings>& taken) {
    for (const auto& t : taken) {
      if (timings.empty()) timings.push_back({t.client, t.peer, {}});
      if (t.client == timings.front().client) timings.front().states.insert(timings.front().states.end(), t.states.begin(), t.states.end());
    }
  };
  const flexnav::IgtlShapeBroadcastSummary summary = broadcast->run(stop, events);
  broadcast.reset();  // the server closes: the client tells what it got
  const std::vector<flexnav::bench::ClientReceipt> got = client.finish();
  device.join();
  std::filesystem::remove(link);
  run.frames = summary.stream.stats.frames;
  run.shapes = summary.shapes;
  run.sent = summary.server.states_sent;
  run.got = got.size();
  if (!timings.empty()) addStages(run, timings.front(), got);  // the one client's
  return run;
}

std::string spreadText(const std::vector<double>& us) {
  const LatencySpread s = spreadOf(us);
  char text[64];
  std::snprintf(text, sizeof text, "%5.0f %5.0f %6.0f", s.p50_us, s.p99_us, s.max_us);
  return text;
}

void printHeader(const Config& c) {
  std::printf("\n%d sensors x %.0f Hz, %.0f s a run, --max-rate-hz %g, the client in its own process; us, p50 p99 max\n",
              c.sensors, c.rate_hz, c.seconds, c.max_rate_hz);
  std::printf("run load frames shapes  sent   got |       total       |     pipeline      |       wait        |       send        |"
              "      deliver      | of it, reading\n");
}

void printRow(int index, const Run& r) {
  std::printf("%3d %4.1f %6llu %6llu %5llu %5llu | %s | %s | %s | %s | %s | %s\n", index, r.load,
              static_cast<unsigned long long>(r.frames), static_cast<unsigned long long>(r.shapes),
              static_cast<unsigned long long>(r.sent), static_cast<unsigned long long>(r.got), spreadText(r.total).c_str(),
              spreadText(r.pipeline).c_str(), spreadText(r.wait).c_str(), spreadText(r.send).c_str(), spreadText(r.deliver).c_str(),
              spreadText(r.read).c_str());
  std::fflush(stdout);
}

void appendCsv(const Config& c, int index, const Run& r) {
  std::ofstream out(c.csv, std::ios::app);
  if (out.tellp() == 0) out << "sensors,rate_hz,run,arrival_s,total_us,pipeline_us,wait_us,send_us,deliver_us,client_read_us\n";
  for (std::size_t i = 0; i < r.total.size(); ++i)
    out << c.sensors << ',' << c.rate_hz << ',' << index << ',' << r.arrival_s[i] << ',' << r.total[i] << ',' << r.pipeline[i]
        << ',' << r.wait[i] << ',' << r.send[i] << ',' << r.deliver[i] << ',' << r.read[i] << '\n';
}

// One row per run and the verdict; true when every run's total p99 met the target.
bool runConfig(const Config& c, const std::string& self) {
  printHeader(c);
  int met = 0;
  double worst = 0.0;
  for (int i = 1; i <= c.runs; ++i) {
    const Run r = runOnce(c, self);
    printRow(i, r);
    if (!c.csv.empty()) appendCsv(c, i, r);
    const double p99 = spreadOf(r.total).p99_us;
    worst = std::max(worst, p99);
    met += p99 <= c.target_us && !r.total.empty() ? 1 : 0;
  }
  std::printf("verdict: %d sensors x %.0f Hz: total p99 <= %.0f us in %d of %d runs (worst %.0f us): %s\n", c.sensors, c.rate_hz,
              c.target_us, met, c.runs, worst, met == c.runs ? "PASS" : "FAIL");
  return met == c.runs;
}

int usage() {
  std::fprintf(stderr, "usage: flexnav_bench_igtl [--sensors N --rate HZ] [--seconds S] [--runs R] [--target-ms T] "
                       "[--max-rate-hz M] [--csv FILE] [--sweep]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--client") return flexnav::bench::runLatencyClient(std::atoi(argv[2]));
  Config one;
  bool chosen = false, sweep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool value = i + 1 < argc;
    if (a == "--sweep") sweep = true;
    else if (a == "--sensors" && value) one.sensors = std::atoi(argv[++i]), chosen = true;
    else if (a == "--rate" && value) one.rate_hz = std::atof(argv[++i]), chosen = true;
    else if (a == "--seconds" && value) one.seconds = std::atof(argv[++i]);
    else if (a == "--runs" && value) one.runs = std::atoi(argv[++i]);
    else if (a == "--target-ms" && value) one.target_us = 1e3 * std::atof(argv[++i]);
    else if (a == "--max-rate-hz" && value) one.max_rate_hz = std::atof(argv[++i]);
    else if (a == "--csv" && value) one.csv = argv[++i];
    else return usage();
  }
  if (one.sensors < 2 || one.sensors > 64 || one.runs < 1) {
    std::fprintf(stderr, "flexnav_bench_igtl: --sensors is 2 to 64, --runs at least 1\n");
    return 2;
  }
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<Config> configs;
  if (sweep) {
    for (double rate : {100.0, 200.0, 400.0, 800.0, 1600.0}) {
      Config step = one;
      step.sensors = chosen ? one.sensors : 64;
      step.rate_hz = rate;
      step.seconds = 5.0;
      step.runs = 1;
      configs.push_back(step);
    }
  } else if (chosen) {
    configs.push_back(one);
  } else {
    Config fast = one;
    fast.sensors = 64;
    fast.rate_hz = 200.0;
    fast.target_us = 3000.0;
    configs = {one, fast};
  }
  bool all = true;
  for (const Config& c : configs) all = runConfig(c, self) && all;
  return all ? 0 : 1;
}
