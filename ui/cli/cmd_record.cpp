// flexnav record: a device's frame stream (pty, serial port, TCP or a recording replayed) into a crash-safe recording.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/shape/shape_reconstructor.h"
#include "io/files/calibration_json.h"
#include "io/files/input_paths.h"
#include "io/files/instrument_json.h"
#include "io/files/output_lock.h"
#include "io/files/transform_json.h"
#include "io/igtl/igtl_drops_json.h"
#include "io/igtl/igtl_pose_receiver.h"
#include "io/live/base_feed_report.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/stream_recorder.h"
#include "io/process/stop_request.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

// Checked now so that a bad file fails before recording, not when the recording is read (its
// shapes within their memory bound too). Its sensor count is the one every frame must have.
std::string instrumentText(const std::string& path, std::size_t& sensors) {
  if (path.empty()) return "";
  const std::string text = fileText(path, "instrument config");
  const InstrumentConfig instrument = parseInstrumentJson(text, path);
  sensors = instrument.sensors.size();
  try {
    checkShapeBound(instrument, ShapeSettings{});
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return text;
}

std::string calibrationText(const std::string& path) {
  if (path.empty()) return "";
  const std::string text = fileText(path, "calibration");
  parseChainCalibration(text, path + ": not a chain calibration (flexnav calibrate --chain)");
  return text;
}

std::optional<NamedTransform> storedTransform(const std::string& path, const RecordedSession& session) {
  if (path.empty()) return std::nullopt;
  return parseNamedTransform(fileText(path, "transform"), path, shapesToModelName(session));
}

struct RecordOptions {
  StreamRecordingOptions stream;
  std::string instrument, calibration, transform, format = "auto";
  bool replace = false;
};

nlohmann::json summaryJson(const std::string& out, const StreamRecordingSummary& summary) {
  const DecoderStats& s = summary.stats;
  return {{"out", out}, {"frames", s.frames}, {"crc_errors", s.crc_errors},
          {"dropped_frames", s.dropped_frames}, {"out_of_order", s.out_of_order},
          {"resyncs", s.resyncs}, {"bytes_skipped", s.bytes_skipped},
          {"unsupported", s.unsupported}, {"long_lines", s.long_lines},
          {"malformed_lines", s.malformed_lines}, {"wrong_sensors", s.wrong_sensors},
          {"time_backwards", s.time_backwards}, {"time_leaps", s.time_leaps},
          {"sequence_jumps", s.sequence_jumps}, {"clock_restarts", s.clock_restarts},
          {"format", wireFormatName(summary.format)},
          {"reconnects", summary.reconnects}, {"device_ended", summary.device_ended},
          {"elapsed_s", summary.elapsed_s}, {"base_poses", summary.base.poses},
          {"base_drops", igtlDropsJson(summary.base.drops)}, {"base", baseFeedJson(summary.base)}};
}

void runRecord(RecordOptions& o) {
  StreamRecordingOptions& stream = o.stream;
  const OutputLock lock(stream.out_path);  // a second run on this --out refuses here
  if (!o.replace && std::filesystem::exists(stream.out_path))
    throw std::invalid_argument(stream.out_path + " exists: give --replace to write over it");
  stream.format = parseWireFormat(o.format);
  if (stream.reconnect && stream.seconds <= 0.0) throw std::invalid_argument("--reconnect needs --seconds");
  stream.session.instrument_json = instrumentText(o.instrument, stream.sensors);
  stream.session.calibration_json = calibrationText(o.calibration);
  stream.session.shapes_to_model = storedTransform(o.transform, stream.session);
  if (!stream.session.base_source.empty()) parseIgtlAddress(stream.session.base_source);  // before anything is opened
  std::cout << summaryJson(stream.out_path, recordStream(stream, stopFlag())).dump() << std::endl;
}

void addRecordOptions(CLI::App& c, RecordOptions& o) {
  c.add_option("--device", o.stream.session.device, "a pty or serial port PATH[?baud=N] (raw 8N1, default 115200), tcp://HOST:PORT, or replay:FILE[?speed=S]: "
               "a recording played back as a device (S = 1 as recorded, the default; 2 twice as fast; 0 as fast as "
               "possible), its first segment, then its end")->required();
  c.add_option("--out", o.stream.out_path, "recording to write")->required();
  c.add_flag("--replace", o.replace, "write over an existing --out (once the new recording holds a frame)");
  c.add_option("--format", o.format, "what the device sends (docs/protocol.md): binary frames, text lines, or auto: the "
               "first intact frame or line settles it, at every opening of the device")
      ->check(CLI::IsMember({"binary", "text", "auto"}))->capture_default_str();
  c.add_option("--seconds", o.stream.seconds, "stop after this long (0: at the device's end)")
      ->check(CLI::Range(0.0, 1e7))->capture_default_str();
  c.add_flag("--reconnect", o.stream.reconnect, "when the device goes away, reopen it with back-off (0.1 s doubling to 2 s) "
             "until --seconds ends; needs --seconds");
  c.add_option("--instrument", o.instrument, "instrument config JSON to store in the recording")->check(CLI::ExistingFile);
  c.add_option("--calibration", o.calibration, "chain calibration JSON to store in the recording")->check(CLI::ExistingFile);
  c.add_option("--transform", o.transform, "InstrumentToModel JSON (flexnav register / frames) to store in the recording: "
               "its readers place the instrument in the model with it")->check(CLI::ExistingFile);
  c.add_option("--base-igtl", o.stream.session.base_source, "HOST:PORT:NAME: the instrument's base tracked by an OpenIGTLink "
               "server (PlusServer's BaseToTracker, say), recorded with the frames; replays place the shape with it");
}

}  // namespace

void addRecordCommand(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* c = app.add_subcommand(
      "record", "Record a device's frame stream (wire protocol v1, binary frames or text lines) to a\n"
      "crash-safe recording (docs/recording.md; text lines are stored as the binary frames they\n"
      "encode). Stops at the device's end (EOF, hang-up), after --seconds, or on SIGINT/SIGTERM;\n"
      "then prints the decoder's counts and the format as JSON. The recording is created at the\n"
      "first intact frame; a run with none writes nothing. An existing --out is replaced only with\n"
      "--replace, and only once the new recording holds its first frame. One run at a time writes an\n"
      "--out: a second refuses at once (an advisory lock, OUT.lock, while the first runs).");
  addRecordOptions(*c, *o);
  c->callback([o] { runRecord(*o); });
}

}  // namespace flexnav
