// flexnav serve-igtl: the live shape (a device or a recording played back) to 3D Slicer and other
// OpenIGTLink clients (io/igtl/igtl_server.h).
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/percentile.h"
#include "io/files/text_format.h"
#include "io/files/transform_json.h"
#include "io/igtl/igtl_drops_json.h"
#include "io/igtl/igtl_pose_receiver.h"
#include "io/igtl/igtl_server.h"
#include "io/igtl/igtl_shape_state.h"
#include "io/live/base_feed_report.h"
#include "io/live/chain_shape_setup.h"
#include "io/offline/recording_shapes.h"
#include "io/live/stream_health.h"
#include "io/live/stream_processor.h"
#include "io/process/stop_request.h"
#include "io/recording/recording.h"
#include "io/transport/host_clock.h"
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

using HeldTransforms = std::vector<std::pair<std::string, Eigen::Matrix4d>>;

HeldTransforms heldTransforms(const std::vector<std::string>& items) {
  HeldTransforms held;
  for (const std::string& item : items) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos) throw std::invalid_argument("--set needs NAME=FILE, got '" + item + "'");
    const std::string name = item.substr(0, equals);
    checkIgtlName(name, "--set");
    held.emplace_back(name, readTransformJson(item.substr(equals + 1)));
  }
  return held;
}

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

IgtlBytes heldMessages(const HeldTransforms& held, const StreamHealth& health) {
  IgtlBytes bytes;
  const std::uint64_t now = unixNow_us();
  for (const auto& [name, matrix] : held) appendTransform(bytes, name, matrix, now);
  appendStatus(bytes, "FlexNav", health.ready() ? IgtlStatusCode::kOk : IgtlStatusCode::kNotReady, health.text, now);
  return bytes;
}

void serve(const ServeOptions& o) {
  const HeldTransforms held = heldTransforms(o.held);
  StreamProcessorSettings settings = processorSettings(o);
  const std::vector<double> arcs = settings.setup.instrument.sensorArcs_mm();
  IgtlServer server(o.server);
  StreamProcessor processor(std::move(settings));  // a bad device fails here, before the line below
  std::cerr << "serve-igtl: listening on " << o.server.bind_address << ":" << server.port() << std::endl;
  const auto start = std::chrono::steady_clock::now();
  auto next_held = start;
  std::vector<double> latencies;
  std::int64_t unix_origin_us = 0;  // the device clock as Unix time: the first frame's arrival less its stream time
  std::uint64_t shapes = 0;
  std::optional<StreamCondition> told;  // the condition the held STATUS tells
  BaseFeedWatch base_watch(o.base_address);
  for (;;) {
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stopFlag() || (o.seconds > 0.0 && elapsed_s >= o.seconds)) break;
    if (auto state = processor.takeNewest(0.05)) {
      if (shapes++ == 0) unix_origin_us = static_cast<std::int64_t>(state->received_unix_us) - static_cast<std::int64_t>(state->t_s * 1e6);
      const auto unix_us = static_cast<std::uint64_t>(unix_origin_us + static_cast<std::int64_t>(state->t_s * 1e6));
      const bool tdata = server.counts().tdata_clients > 0;
      server.publish(std::make_shared<const IgtlState>(
          igtlStateOfShape(state->shape, state->quality, arcs, unix_us, state->received, tdata)));
    }
    const StreamProcessorCounts counts = processor.counts();
    if (!counts.error.empty()) throw std::runtime_error(processor.counts().error);
    if (!o.base_address.empty())
      if (auto line = base_watch.check(counts.base, elapsed_s)) std::cerr << "serve-igtl: " << *line << std::endl;
    const StreamHealth health = streamHealth(counts, std::chrono::steady_clock::now());
    if (health.condition != told) server.setHeld(heldMessages(held, health));  // at once, not at the next second
    told = health.condition;
    if (std::chrono::steady_clock::now() >= next_held || !counts.running) {
      server.setHeld(heldMessages(held, health));
      next_held += std::chrono::seconds(1);
      const std::vector<double> taken = server.takeLatencies_us();
      latencies.insert(latencies.end(), taken.begin(), taken.end());
      const IgtlServerCounts c = server.counts();
      std::cerr << formatted("serve-igtl: %.0f s, %llu frames, %llu clients, %llu states sent\n", elapsed_s,
                             static_cast<unsigned long long>(counts.stats.frames),
                             static_cast<unsigned long long>(c.clients_now), static_cast<unsigned long long>(c.states_sent));
    }
    if (!counts.running && !processor.hasNewState()) break;  // the device ended and its last shape went out
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let clients take the last state and status
  processor.stop();
  const std::vector<double> taken = server.takeLatencies_us();
  latencies.insert(latencies.end(), taken.begin(), taken.end());
  const StreamProcessorCounts counts = processor.counts();
  const IgtlServerCounts c = server.counts();
  const nlohmann::json report = {{"port", server.port()}, {"frames", counts.stats.frames}, {"shapes", shapes},
                                 {"crc_errors", counts.stats.crc_errors}, {"dropped_frames", counts.stats.dropped_frames},
                                 {"wrong_sensors", counts.stats.wrong_sensors}, {"time_backwards", counts.stats.time_backwards},
                                 {"time_leaps", counts.stats.time_leaps}, {"sequence_jumps", counts.stats.sequence_jumps},
                                 {"clients_accepted", c.clients_accepted}, {"clients_refused", c.clients_refused},
                                 {"clients_timed_out", c.clients_timed_out}, {"clients_lost", c.clients_lost},
                                 {"client_drops", igtlDropsJson(c.drops)}, {"base_drops", igtlDropsJson(counts.base.drops)},
                                 {"states_sent", c.states_sent},
                                 {"states_superseded", c.states_superseded},
                                 {"latency_p50_us", percentile(latencies, 0.5)}, {"latency_p99_us", percentile(latencies, 0.99)},
                                 {"base", baseFeedJson(counts.base)}};
  std::cout << report.dump() << std::endl;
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
