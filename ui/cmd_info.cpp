// flexnav info: what a recording holds, as JSON: frames, sensors, rate, duration, the decoder's
// error counts, and whether its tail was cut short by a crash.
#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "io/recording.h"
#include "ui/commands.h"

namespace flexnav {

namespace {

double rounded(double value, double step) { return std::round(value / step) * step; }

nlohmann::json recordingInfo(const std::string& path) {
  RecordingReader reader(path);
  DecodedFrame frame;
  std::uint64_t first_us = 0, last_us = 0;
  bool any = false;
  while (reader.nextFrame(frame)) {
    if (frame.out_of_order) continue;  // late frames do not stretch the span
    if (!any) first_us = frame.timestamp_us;
    last_us = frame.timestamp_us;
    any = true;
  }
  const DecoderStats& stored = reader.storedStats();
  const DecoderStats& live = reader.liveStats();
  // Device-clock intervals between the first and the last frame: every frame sent counts one,
  // the lost ones too.
  const double span_s = static_cast<double>(last_us - first_us) * 1e-6;
  const double intervals = static_cast<double>(stored.frames - stored.out_of_order + stored.dropped_frames) - 1.0;
  const double rate_hz = span_s > 0.0 ? intervals / span_s : 0.0;
  const double duration_s = rate_hz > 0.0 ? span_s + 1.0 / rate_hz : 0.0;
  const RecordingHeader& h = reader.header();
  return {{"file", path}, {"format_version", kRecordingFormatVersion}, {"device", h.device},
          {"started_utc", h.started_utc}, {"sensors", h.sensors}, {"frames", stored.frames},
          {"rate_hz", rounded(rate_hz, 1e-3)}, {"duration_s", rounded(duration_s, 1e-6)}, {"crc_errors", live.crc_errors},
          {"dropped_frames", stored.dropped_frames}, {"resyncs", live.resyncs},
          {"out_of_order", stored.out_of_order}, {"bytes_skipped", live.bytes_skipped},
          {"unsupported_frames", live.unsupported}, {"has_instrument", !h.instrument_json.empty()},
          {"has_calibration", !h.calibration_json.empty()},
          {"truncated_tail", reader.tail() != RecordingTail::kComplete}, {"tail", tailName(reader.tail())},
          {"tail_bytes_ignored", reader.fileBytes() - reader.tailOffset()}};
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "info", "Describe a recording as JSON: frames, sensors, rate_hz and duration_s (device clock),\n"
      "crc_errors and resyncs (the live decoder's), dropped_frames (sequence gaps, so corrupted\n"
      "frames count there too), truncated_tail / tail (complete, truncated by a crash, damaged)\n"
      "and tail_bytes_ignored. A cut or damaged tail is reported, not an error.");
  c->add_option("REC", *path, "recording from flexnav record")->required();
  c->callback([path] { std::cout << recordingInfo(*path).dump(2) << "\n"; });
}

}  // namespace flexnav
