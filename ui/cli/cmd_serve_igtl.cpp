// flexnav serve-igtl: the live shape (a device or a recording played back) to 3D Slicer and other
// OpenIGTLink clients (io/igtl/igtl_server.h).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/files/text_format.h"
#include "io/files/transform_json.h"
#include "io/igtl/igtl_drops_json.h"
#include "io/igtl/igtl_pose_receiver.h"
#include "io/live/base_feed_report.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/igtl_shape_broadcast.h"
#include "io/offline/recording_shapes.h"
#include "io/process/stop_request.h"
#include "io/recording/recording.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

struct ServeOptions {
  std::string device, recording, instrument, calibration, base_address;
  double speed = 1.0;
  IgtlServerSettings server;
  std::vector<std::string> held;  // NAME=FILE
  double seconds = 0.0;
  double cradle_s = 3.0;
};

StreamProcessorSettings processorSettings(const ServeOptions& o) {
  StreamProcessorSettings settings;
  if (!o.recording.empty()) {
    settings.device = "replay:" + o.recording + "?speed=" + formatted("%g", o.speed);
    settings.setup = recordingShapeSetup(o.recording, RecordingReader(o.recording).header(), o.instrument, o.calibration);
    settings.reconnect = false;
    if (!o.base_address.empty()) throw std::invalid_argument("--base-igtl goes with --device");
  } else {
    if (o.instrument.empty()) throw std::invalid_argument("--device needs --instrument");
    if (!o.base_address.empty()) parseIgtlAddress(o.base_address);
    settings.device = o.device;
    settings.setup = readChainShapeSetup(o.instrument, o.calibration);
    settings.base_address = o.base_address;
  }
  settings.setup.settings.every_s = 0.0;  // every frame: the server sends the newest
  settings.setup.settings.cradle_s = o.cradle_s;
  settings.setup.settings.cradle_if_rested = true;
  return settings;
}

NamedTransforms heldTransforms(const std::vector<std::string>& items) {
  NamedTransforms held;
  for (const std::string& item : items) {
    const auto [name, path] = splitNamedFile(item, "--set");
    checkIgtlName(name, "--set");
    held.push_back({name, readTransformJson(path)});
  }
  return held;
}

IgtlShapeBroadcastSettings broadcastSettings(const ServeOptions& o) {
  IgtlShapeBroadcastSettings settings;
  settings.held = heldTransforms(o.held);
  settings.processor = processorSettings(o);
  settings.server = o.server;
  settings.seconds = o.seconds;
  return settings;
}

// "pipeline 410/920 us, wait 8100/16300 us, send 30/50 us" (p50/p99).
std::string latencyText(const IgtlClientLatency& l) {
  return formatted("pipeline %.0f/%.0f us, wait %.0f/%.0f us, send %.0f/%.0f us", l.pipeline.p50_us, l.pipeline.p99_us,
                   l.wait.p50_us, l.wait.p99_us, l.send.p50_us, l.send.p99_us);
}

void printProgress(const IgtlShapeBroadcastProgress& p) {
  std::string line = formatted("serve-igtl: %.0f s, %llu frames, %llu clients, %llu states sent", p.elapsed_s,
                               static_cast<unsigned long long>(p.frames), static_cast<unsigned long long>(p.clients_now),
                               static_cast<unsigned long long>(p.states_sent));
  for (const IgtlClientLatency& c : p.clients) line += "; " + c.peer + " p50/p99 " + latencyText(c);
  std::cerr << line << "\n";
}

// One line per client once the broadcast ended.
void printClients(const std::vector<IgtlClientLatency>& clients) {
  for (const IgtlClientLatency& c : clients)
    std::cerr << formatted("serve-igtl: client %s: %zu states, latency %.0f/%.0f us: ", c.peer.c_str(), c.states,
                           c.total.p50_us, c.total.p99_us)
              << latencyText(c) << " (p50/p99)\n";
}

nlohmann::json spreadJson(const std::string& part, const LatencySpread& spread) {
  return {{part + "_p50_us", spread.p50_us}, {part + "_p99_us", spread.p99_us}, {part + "_max_us", spread.max_us}};
}

nlohmann::json clientJson(const IgtlClientLatency& c) {
  nlohmann::json j = {{"client", c.client}, {"peer", c.peer}, {"states", c.states}};
  for (const auto& [part, spread] : {std::pair{"pipeline", c.pipeline}, {"wait", c.wait}, {"send", c.send}, {"latency", c.total}})
    j.update(spreadJson(part, spread));
  return j;
}

nlohmann::json summaryJson(const IgtlShapeBroadcastSummary& s) {
  const DecoderStats& stats = s.stream.stats;
  const IgtlServerCounts& c = s.server;
  nlohmann::json clients = nlohmann::json::array();
  for (const IgtlClientLatency& client : s.clients) clients.push_back(clientJson(client));
  return {{"port", s.port}, {"frames", stats.frames}, {"shapes", s.shapes},
          {"crc_errors", stats.crc_errors}, {"dropped_frames", stats.dropped_frames},
          {"wrong_sensors", stats.wrong_sensors}, {"time_backwards", stats.time_backwards},
          {"time_leaps", stats.time_leaps}, {"sequence_jumps", stats.sequence_jumps},
          {"clients_accepted", c.clients_accepted}, {"clients_refused", c.clients_refused},
          {"clients_timed_out", c.clients_timed_out}, {"clients_lost", c.clients_lost},
          {"client_drops", igtlDropsJson(c.drops)}, {"base_drops", igtlDropsJson(s.stream.base.drops)},
          {"states_sent", c.states_sent}, {"states_superseded", c.states_superseded},
          {"latency_p50_us", s.latency_p50_us}, {"latency_p99_us", s.latency_p99_us},
          {"pipeline_p50_us", s.pipeline_p50_us}, {"pipeline_p99_us", s.pipeline_p99_us}, {"clients", clients},
          {"base", baseFeedJson(s.stream.base)}};
}

void serve(const ServeOptions& o) {
  IgtlShapeBroadcast broadcast(broadcastSettings(o));  // a bad device fails here, before the line below
  std::cerr << "serve-igtl: listening on " << o.server.bind_address << ":" << broadcast.port() << std::endl;
  IgtlShapeBroadcastEvents events;
  events.each_second = printProgress;
  events.base_line = [](const std::string& line) { std::cerr << "serve-igtl: " << line << std::endl; };
  const IgtlShapeBroadcastSummary summary = broadcast.run(stopFlag(), events);
  printClients(summary.clients);
  std::cout << summaryJson(summary).dump() << std::endl;
}

}  // namespace

void addServeIgtlCommand(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* c = app.add_subcommand(
      "serve-igtl", "Serve the live shape to 3D Slicer (OpenIGTLink IGTLink module) and other OpenIGTLink\n"
      "clients (protocol v2): per shape a TRANSFORM per sensor (Sensor07ToTracker), BaseToTracker and\n"
      "the centreline as POLYDATA `Centreline` (point scalar ArcLength, mm); TDATA `FlexNav` with every\n"
      "sensor to clients that send STT_TDATA; STATUS `FlexNav` and the --set transforms to each new\n"
      "client and every second. \"Tracker\" is the frame the shapes are in. Header times are the\n"
      "device clock as Unix time. A slow client gets the newest shape, never a backlog. Stops at the\n"
      "stream's end, after --seconds, or on SIGINT/SIGTERM, then prints its counts as JSON.");
  auto* device = c->add_option("--device", o->device, "a pty or serial port, tcp://HOST:PORT or replay:FILE[?speed=S] (flexnav record --help)");
  auto* recording = c->add_option("--recording", o->recording, "a recording to play back as the device (with its tracked base, "
                                  "if it recorded one)")->check(CLI::ExistingFile);
  device->excludes(recording);
  c->add_option("--instrument", o->instrument, "instrument config JSON (needed with --device; a recording's own otherwise)")
      ->check(CLI::ExistingFile);
  c->add_option("--base-igtl", o->base_address, "--device: HOST:PORT:NAME, the instrument's base tracked by an "
                "OpenIGTLink server (PlusServer's BaseToTracker); without it the base stays at the instrument's pose");
  c->add_option("--calibration", o->calibration, "chain calibration JSON (a recording's own otherwise)")->check(CLI::ExistingFile);
  c->add_option("--speed", o->speed, "--recording: 1 as recorded, 2 twice as fast")->check(CLI::Range(0.01, 100.0))->capture_default_str();
  c->add_option("--port", o->server.port, "TCP port (0: a free one, told on stderr)")->check(CLI::Range(0, 65535))->capture_default_str();
  c->add_option("--bind", o->server.bind_address, "IPv4 address to listen on (0.0.0.0: every interface)")->capture_default_str();
  c->add_option("--max-rate-hz", o->server.max_rate_hz, "at most this many shapes a second to each client (0: every shape)")
      ->check(CLI::Range(0.0, 10000.0))->capture_default_str();
  c->add_option("--set", o->held, "NAME=FILE: a fixed transform to serve (flexnav register / frames JSON), e.g. "
                "ModelToTracker=T.json (repeat)");
  c->add_option("--seconds", o->seconds, "stop after this long (0: at the stream's end)")->check(CLI::Range(0.0, 1e7))->capture_default_str();
  c->add_option("--cradle-s", o->cradle_s, "the instrument rests straight in its cradle this long at the start")
      ->check(CLI::Range(0.0, 600.0))->capture_default_str();
  c->callback([o] {
    if (o->device.empty() && o->recording.empty()) throw std::invalid_argument("give --device DEV or --recording REC");
    serve(*o);
  });
}

}  // namespace flexnav
