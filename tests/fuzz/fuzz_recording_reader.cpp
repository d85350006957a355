// libFuzzer target for the recording reader: any file must open or be refused with one clean
// line, and reading it must end, skipping damage, with the frames, the damage and the ignored
// tail adding up to no more than the file. The instrument and calibration in its header are
// parsed as `replay` and the ParaView reader parse them. See fuzz_frame_decoder.cpp for how to run.
#include <cstddef>
#include <cstdint>

#include "io/files/calibration_json.h"
#include "io/files/instrument_json.h"
#include "io/files/raw_scale_json.h"
#include "io/recording/recording.h"
#include "tests/fuzz/fuzz_support.h"

using namespace flexnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::scratchFile(data, size, ".fnrec");
  fuzz::expectCleanOutcome(data, size, [&] {
    RecordingReader reader(path);
    DecodedFrame frame;
    std::uint64_t frames = 0;
    while (reader.nextFrame(frame)) {
      if (frame.sensors.empty() || frame.sensors.size() > 64) __builtin_trap();
      ++frames;
    }
    if (reader.tailOffset() > reader.fileBytes() || reader.damage().bytes > reader.fileBytes()) __builtin_trap();
    if (reader.storedStats().frames != frames) __builtin_trap();
    const RecordingHeader& header = reader.header();
    if (!header.instrument_json.empty()) {
      fuzz::expectCleanOutcome(data, size, [&] { parseInstrumentJson(header.instrument_json, path); });
      fuzz::expectCleanOutcome(data, size, [&] { rawScaleOfInstrument(header.instrument_json, path); });
    }
    if (!header.calibration_json.empty()) parseChainCalibration(header.calibration_json, path);
  });
  return 0;
}
