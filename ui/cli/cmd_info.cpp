// flexnav info: what a recording holds, as JSON: frames, sensors, rate, duration, the decoder's
// error counts, and whether its tail was cut short by a crash.
#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "io/recording/recording.h"
#include "io/recording/recording_timing.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

double rounded(double value, double per_unit) { return std::round(value * per_unit) / per_unit; }

nlohmann::json recordingInfo(const std::string& path) {
  RecordingReader reader(path);
  const RecordingTiming timing = readRecordingTiming(reader);
  const DecoderStats stored = reader.storedStats();
  const DecoderStats& live = reader.liveStats();
  const RecordingHeader& h = reader.header();
  return {{"file", path}, {"format_version", reader.formatVersion()}, {"device", h.device},
          {"started_utc", h.started_utc}, {"sensors", h.sensors}, {"frames", stored.frames},
          {"rate_hz", rounded(timing.rate_hz, 1e3)}, {"duration_s", rounded(timing.duration_s, 1e6)}, {"crc_errors", live.crc_errors},
          {"dropped_frames", stored.dropped_frames}, {"resyncs", live.resyncs},
          {"out_of_order", stored.out_of_order}, {"bytes_skipped", live.bytes_skipped},
          {"unsupported_frames", live.unsupported}, {"long_lines", live.long_lines},
          {"malformed_lines", live.malformed_lines}, {"wrong_sensors", live.wrong_sensors + stored.wrong_sensors},
          {"time_backwards", live.time_backwards + stored.time_backwards},
          {"time_leaps", live.time_leaps + stored.time_leaps}, {"sequence_jumps", stored.sequence_jumps},
          {"clock_restarts", live.clock_restarts}, {"wire_format", h.wire_format}, {"has_instrument", !h.instrument_json.empty()},
          {"has_calibration", !h.calibration_json.empty()}, {"has_instrument_to_model", h.shapes_to_model.has_value()},
          {"base_source", h.base_source}, {"base_poses", reader.basePoses().size()}, {"segments", reader.segment() + 1},
          {"truncated_tail", reader.tail() != RecordingTail::kComplete}, {"tail", tailName(reader.tail())},
          {"tail_bytes_ignored", reader.fileBytes() - reader.tailOffset()},
          {"damaged_spans", reader.damage().spans}, {"damaged_bytes", reader.damage().bytes}};
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "info", "Describe a recording as JSON: frames, sensors, rate_hz and duration_s (device clock),\n"
      "crc_errors and resyncs (the live decoder's), dropped_frames (sequence gaps, so corrupted\n"
      "frames count there too), truncated_tail / tail (complete, truncated by a crash, damaged)\n"
      "and tail_bytes_ignored, damaged_spans / damaged_bytes (bad records passed over: the sound\n"
      "records after them are read), frames refused for lying (wrong_sensors, time_backwards,\n"
      "time_leaps), sequence_jumps and clock_restarts (kept). A cut or damaged recording is reported,\n"
      "not an error.");
  c->add_option("REC", *path, "recording from flexnav record")->required();
  c->callback([path] { std::cout << recordingInfo(*path).dump(2) << "\n"; });
}

}  // namespace flexnav
