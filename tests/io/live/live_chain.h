#pragma once
// The live tests' chain: the demo colonoscope without a cradle and the virtual device's frames,
// generated or in a recording.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/sim/raw_chain_generator.h"
#include "io/live/chain_shape_setup.h"
#include "io/protocol/frame_decoder.h"
#include "io/recording/recording.h"

namespace flexnav::testing {

inline std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("flexnav_live_" + std::to_string(::getpid()) + "_" + name)).string();
}

inline std::string demoInstrumentPath() { return std::string(FLEXNAV_SOURCE_DIR) + "/resources/instruments/demo_colonoscope.json"; }

// The demo colonoscope (32 sensors, 1600 mm) without a cradle: the virtual device's sensors sit
// at the base orientation already and rock from the first sample, which no rest check passes
// (docs/live.md). Its samples here have no sensor errors (the int16 counts only): uncalibrated
// datasheet errors (hard iron up to 40 uT) would scramble the headings.
inline ChainShapeSetup liveSetup(double every_s = 0.0) {
  ChainShapeSetup setup = readChainShapeSetup(demoInstrumentPath(), "");
  setup.settings.cradle_s = 0.0;
  setup.settings.every_s = every_s;
  return setup;
}

inline DecodedFrame generatedFrame(RawChainGenerator& generator, std::uint64_t index, double rate_hz) {
  DecodedFrame frame;
  frame.sequence = static_cast<std::uint16_t>(index);
  frame.timestamp_us = static_cast<std::uint64_t>(std::llround(static_cast<double>(index) * 1e6 / rate_hz));
  frame.sensors = generator.sample(index);
  return frame;
}

// A test recording's header: `sensors` a frame, the instrument config's text (empty: none).
inline RecordingHeader testHeader(int sensors, const std::string& instrument_json) {
  RecordingHeader header;
  header.sensors = sensors;
  header.device = "test";
  header.started_utc = "2026-01-01T00:00:00Z";
  header.instrument_json = instrument_json;
  return header;
}

// `frames` frames of the virtual device's chain at `rate_hz`, in a recording with the instrument.
inline void writeRecording(const std::string& path, int frames, double rate_hz, const std::string& instrument_json) {
  RecordingWriter writer(path, testHeader(32, instrument_json));
  RawChainGenerator generator(32, rate_hz, MemsSpec::idealQuantised(), EarthModel(), 3);
  for (int i = 0; i < frames; ++i)
    writer.addFrame(generatedFrame(generator, i, rate_hz), 1'700'000'000'000'000ull + static_cast<std::uint64_t>(i) * 5000);
  writer.flush();
}

}  // namespace flexnav::testing
