// Latency of the live view: a virtual microcontroller thread in this process writes frames to a
// real pseudo-terminal (the firmware encoder, io/sim/virtual_device.h) and notes when each frame's
// last byte went out; the consumer drives a vtkFlexNavDeviceSource and notes when the
// vtkPolyData of each frame's sequence number exists. Prints p50, p99 and max latency, the
// frames lost on the way, the states a newer one superseded, and the resident memory's growth.
//   flexnav_bench_live [--sensors 32] [--rate 200] [--seconds 20]
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include "core/common/instrument.h"
#include "io/sim/virtual_device.h"
#include "io/files/instrument_json.h"
#include "vtkFlexNavDeviceSource.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::int64_t kNotSeen = -1;

struct Options {
  int sensors = 32;
  double rate_hz = 200.0;
  double seconds = 20.0;
};

Options parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const double value = std::atof(argv[i + 1]);
    if (key == "--sensors") o.sensors = static_cast<int>(value);
    else if (key == "--rate") o.rate_hz = value;
    else if (key == "--seconds") o.seconds = value;
    else throw std::invalid_argument("unknown option " + key + " (--sensors N --rate HZ --seconds S)");
  }
  if (o.sensors < 1 || o.sensors > 64 || o.rate_hz <= 0 || o.seconds <= 0 || o.seconds * o.rate_hz >= 65536)
    throw std::invalid_argument("need 1..64 sensors, a positive rate and fewer than 65536 frames");
  return o;
}

double residentMiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

std::int64_t nanoseconds(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

// A 1600 mm chain of `sensors` sensors ending 20 mm before the tip, written for the source to read.
std::string writeInstrument(int sensors, const std::string& path) {
  const double spacing = 1500.0 / sensors;
  std::ofstream(path) << flexnav::instrumentToJson(flexnav::makeUniformChain("bench", 1600.0, 13.0, sensors, spacing, 20.0));
  return path;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * static_cast<double>(values.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parseOptions(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexnav_bench_live: %s\n", e.what());
    return 2;
  }
  const std::string dir = std::filesystem::temp_directory_path() / ("flexnav_bench_live_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string link = dir + "/ttyFLEX", instrument = writeInstrument(o.sensors, dir + "/instrument.json");
  std::vector<std::atomic<std::int64_t>> written(65536), shown(65536);
  for (std::size_t i = 0; i < written.size(); ++i) written[i] = shown[i] = kNotSeen;

  flexnav::VirtualDeviceSettings device;
  device.sensors = o.sensors;
  device.rate_hz = o.rate_hz;
  device.seconds = o.seconds;
  device.link_path = link;
  device.mems = flexnav::MemsSpec::idealQuantised();  // a sensible shape without a chain calibration
  device.on_frame_written = [&](std::uint16_t sequence, Clock::time_point at) { written[sequence] = nanoseconds(at); };
  flexnav::VirtualDeviceCounts sent;
  std::atomic<bool> device_done{false};
  std::thread microcontroller([&] {
    std::ostringstream line;
    sent = flexnav::runVirtualDevice(device, line);
    device_done = true;
  });
  if (!flexnav::waitForDevice(link, 5.0)) {
    microcontroller.join();
    std::fprintf(stderr, "flexnav_bench_live: the virtual device's link %s did not appear\n", link.c_str());
    return 1;
  }

  vtkNew<vtkFlexNavDeviceSource> source;
  source->SetDevice(link.c_str());
  source->SetInstrumentFile(instrument.c_str());
  source->SetCradleSeconds(0.0);  // the virtual device's sensors rock from the start (no still cradle)
  source->SetReconnect(false);
  if (!source->Connect()) return 1;
  const double rss_start = residentMiB();
  std::uint64_t updates = 0;
  while (!device_done || source->IsConnected()) {
    if (!source->WaitForNewState(0.1)) continue;
    source->Update();
    vtkDataArray* sequence = source->GetOutput()->GetFieldData()->GetArray("Sequence");
    if (sequence && sequence->GetTuple1(0) >= 0) shown[static_cast<int>(sequence->GetTuple1(0))] = nanoseconds(Clock::now());
    ++updates;
  }
  microcontroller.join();
  source->Modified();  // the final counts, after the last state
  source->Update();
  const double rss_end = residentMiB();
  vtkFieldData* fields = source->GetOutput()->GetFieldData();
  const auto field = [&](const char* name) { return static_cast<std::uint64_t>(fields->GetArray(name)->GetTuple1(0)); };

  std::vector<double> latencies_ms;
  for (std::size_t i = 0; i < written.size(); ++i)
    if (written[i] != kNotSeen && shown[i] != kNotSeen)
      latencies_ms.push_back(std::max<double>(0.0, static_cast<double>(shown[i] - written[i]) * 1e-6));
  const std::uint64_t decoded = field("Frames");
  std::printf("{\"sensors\": %d, \"rate_hz\": %g, \"seconds\": %g, \"frames_sent\": %llu, \"frames_unsent\": %llu, "
              "\"frames_decoded\": %llu, \"frames_lost\": %llu, \"crc_errors\": %llu, \"updates\": %llu, "
              "\"states_dropped\": %llu, \"latency_ms\": {\"measured\": %zu, \"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, "
              "\"rss_mib\": {\"start\": %.1f, \"end\": %.1f, \"growth\": %.1f}}\n",
              o.sensors, o.rate_hz, o.seconds, static_cast<unsigned long long>(sent.frames_sent),
              static_cast<unsigned long long>(sent.frames_unsent), static_cast<unsigned long long>(decoded),
              static_cast<unsigned long long>(sent.frames_sent + sent.frames_unsent - decoded),
              static_cast<unsigned long long>(field("CrcErrors")), static_cast<unsigned long long>(updates),
              static_cast<unsigned long long>(field("StatesDropped")), latencies_ms.size(), percentile(latencies_ms, 0.5),
              percentile(latencies_ms, 0.99), percentile(latencies_ms, 1.0), rss_start, rss_end, rss_end - rss_start);
  std::filesystem::remove_all(dir);
  return 0;
}
