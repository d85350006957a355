// flexnav simulate: an IMU chain on a moving instrument, with ground truth; or, with --stream pty,
// a virtual microcontroller streaming raw frames over a pseudo-terminal.
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "io/sim/simulated_stream.h"
#include "io/sim/virtual_device.h"
#include "io/files/atomic_file.h"
#include "io/sim/loop_truth_json.h"
#include "io/sim/simulation_files.h"
#include "io/igtl/igtl_server.h"
#include "ui/cli/commands.h"
#include "ui/common/simulation_setup.h"

namespace flexnav {

namespace {

struct StreamOptions {
  std::string transport;  // empty: write files instead
  int sensors = 32;
  bool text_lines = false;
  double corrupt_rate = 0.0;
  double drop_rate = 0.0;
  double wait_reader_s = 10.0;
  std::string link_path;
  std::string motion = "rocking";  // or "scenario"
  double speed = 1.0;
  int serve_base_port = -1;        // the simulated tracker's OpenIGTLink port; -1: none
  double base_rate_hz = 50.0;
};

void addStreamOptions(CLI::App& c, StreamOptions& o) {
  c.add_option("--stream", o.transport,
               "pty: be a virtual microcontroller instead of writing files. Opens a pseudo-terminal, prints "
               "its device path as the first stdout line, waits up to --wait-reader s for a reader (then "
               "streams anyway), streams wire-protocol v1 frames (or, with --text, lines) in real time for "
               "--seconds at --rate, lets the reader drain and hangs up. Samples come from a cheap generator "
               "(each sensor rocking a few degrees under gravity and the Earth field, through the --noise error "
               "model and its int16 scaling), or with --motion scenario from the scenario itself. Ends with one JSON line on stderr: frames_sent (frames written "
               "whole, corrupted ones included), frames_corrupted (of those sent), frames_dropped (skipped, "
               "their sequence numbers too), frames_unsent (not taken whole by the pty: no reader or it stalled)")
      ->check(CLI::IsMember({"pty"}));
  c.add_option("--sensors", o.sensors, "--stream: sensors in the chain")->check(CLI::Range(1, 64))->capture_default_str();
  c.add_flag("--text", o.text_lines, "--stream: send the protocol's plain text lines ($FN1,...*XX, docs/protocol.md) "
              "instead of binary frames");
  c.add_option("--corrupt-rate", o.corrupt_rate, "--stream: fraction of frames sent with one sample byte changed, so their "
               "CRC fails (with --text: one digit of a count, so the line's checksum fails)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  c.add_option("--drop-rate", o.drop_rate, "--stream: fraction of frames not sent (a sequence gap)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  c.add_option("--wait-reader", o.wait_reader_s, "--stream: seconds to wait for a reader to open the device")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  c.add_option("--link", o.link_path, "--stream: also make this symlink to the device path while streaming (a stable name "
               "across restarts, as udev gives a USB serial port)");
  c.add_option("--motion", o.motion, "--stream: rocking (the cheap generator, --sensors of them) or scenario: the simulated "
               "--scenario itself on its instrument, computed first, its files (the truth) written to --out, then streamed")
      ->check(CLI::IsMember({"rocking", "scenario"}))->capture_default_str();
  c.add_option("--speed", o.speed, "--stream: frames go out this many times faster than real time (their time stamps "
               "stay the device's)")->check(CLI::Range(0.01, 100.0))->capture_default_str();
  c.add_option("--serve-base", o.serve_base_port, "--motion scenario: be the optical tracker too: an OpenIGTLink server on "
               "127.0.0.1:PORT (0: a free one, told on stderr) sending the base's pose as TRANSFORM BaseToTracker, as "
               "PlusServer does, for record/serve-igtl --base-igtl 127.0.0.1:PORT:BaseToTracker")
      ->check(CLI::Range(0, 65535));
  c.add_option("--base-rate", o.base_rate_hz, "--serve-base: poses a second (trackers send 20-60)")
      ->check(CLI::Range(1.0, 1000.0))->capture_default_str();
}

SimulationResult simulateForStreaming(const SimulationOptions& options, const std::string& out, PreparedSimulation& sim) {
  sim = prepareSimulation(options);
  prepareOutputFolder(out);
  std::cerr << sim.description << "\n";
  SimulationResult result = runWithProgress(sim);
  for (const auto& path : writeSimulation(out, result, sim.instrument, sim.settings).paths) std::cerr << "wrote " << path << "\n";
  if (sim.loop) std::cerr << "wrote " << writeLoopTruth(out, *sim.loop) << "\n";
  return result;
}

VirtualDeviceSettings deviceSettings(const SimulationOptions& sim, const StreamOptions& stream) {
  VirtualDeviceSettings s;
  s.sensors = stream.sensors;
  s.rate_hz = sim.settings.rate_hz;
  s.seconds = sim.seconds;
  s.seed = sim.settings.seed;
  s.earth = sim.settings.earth;
  if (sim.noise == "none") s.mems = MemsSpec::idealQuantised();  // no errors, the same int16 scaling and range
  s.text_lines = stream.text_lines;
  s.corrupt_rate = stream.corrupt_rate;
  s.drop_rate = stream.drop_rate;
  s.wait_reader_s = stream.wait_reader_s;
  s.link_path = stream.link_path;
  s.speed = stream.speed;
  return s;
}

void streamOverPty(const SimulationOptions& sim, const StreamOptions& stream, const std::string& out) {
  if (stream.corrupt_rate + stream.drop_rate > 1.0)
    throw std::invalid_argument("--corrupt-rate plus --drop-rate must not exceed 1");
  const bool scenario = stream.motion == "scenario";
  if (stream.serve_base_port >= 0 && !scenario) throw std::invalid_argument("--serve-base needs --motion scenario");
  PreparedSimulation prepared;
  std::optional<SimulationResult> played;
  std::optional<IgtlServer> tracker;
  if (scenario) played = simulateForStreaming(sim, out, prepared);
  if (stream.serve_base_port >= 0) {
    IgtlServerSettings settings;
    settings.port = stream.serve_base_port;
    settings.max_rate_hz = 0.0;
    tracker.emplace(settings);
    std::cerr << "tracker: BaseToTracker on 127.0.0.1:" << tracker->port() << std::endl;
  }
  VirtualDeviceSettings s = deviceSettings(sim, stream);
  if (played) streamSimulation(s, *played, prepared.instrument.sensors.size(), prepared.settings);
  if (tracker) s.on_frame_due = simulatedTracker(*tracker, *played, s.rate_hz, stream.base_rate_hz);
  const VirtualDeviceCounts counts = runVirtualDevice(s, std::cout);
  const nlohmann::json line = {{"frames_sent", counts.frames_sent}, {"frames_corrupted", counts.frames_corrupted},
                               {"frames_dropped", counts.frames_dropped}, {"frames_unsent", counts.frames_unsent}};
  std::cerr << line.dump() << std::endl;
}

void writeSimulationFiles(const SimulationOptions& options, const std::string& out) {
  const PreparedSimulation sim = prepareSimulation(options);
  prepareOutputFolder(out);
  std::cout << sim.description << "\n";
  const SimulationResult result = runWithProgress(sim);
  const SimulationFiles files = writeSimulation(out, result, sim.instrument, sim.settings);
  std::cout << result.sample_times << " samples x " << sim.instrument.sensors.size() << " sensors at "
            << sim.settings.rate_hz << " Hz, " << result.saturated_samples << " saturated\n";
  for (const auto& path : files.paths) std::cout << "wrote " << path << "\n";
  if (sim.loop) std::cout << "wrote " << writeLoopTruth(out, *sim.loop) << "\n";
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto options = std::make_shared<SimulationOptions>();
  auto stream = std::make_shared<StreamOptions>();
  auto out = std::make_shared<std::string>("out/sim");
  CLI::App* c = app.add_subcommand(
      "simulate", "Simulate the IMU chain of a moving instrument and write it with ground truth:\n"
      "imu.csv, truth_poses.csv, truth_centreline.csv (every 1 mm), base.csv, instrument.json,\n"
      "truth_sensors.json, and truth_loop.json with --loop-bulge-mm. With --stream pty: a virtual microcontroller streaming frames instead.");
  addSimulationOptions(*c, *options);
  addStreamOptions(*c, *stream);
  c->add_option("--out", *out, "output folder")->capture_default_str();
  c->callback([options, stream, out] {
    if (stream->transport.empty()) writeSimulationFiles(*options, *out);
    else streamOverPty(*options, *stream, *out);
  });
}

}  // namespace flexnav
