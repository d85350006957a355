#pragma once
// The raw-count scale factors of an instrument's sensors: the optional `raw_scale` object of
// the instrument config, {"accel_mps2_per_count", "gyro_radps_per_count", "mag_uT_per_count"};
// without it, the ICM-20948 LSBs (core/common/raw_counts.h), which `simulate` quantises with too.
#include <string>

#include "core/common/raw_counts.h"

namespace flexnav {

struct InstrumentRawScale {
  RawScale scale;
  bool from_config = false;  // false: the ICM-20948 defaults
};

/// Throws std::runtime_error "SOURCE: reason" on a raw_scale that is not three positive numbers.
InstrumentRawScale rawScaleOfInstrument(const std::string& instrument_json, const std::string& source);
/// The same from the instrument config's file (already read and checked by readInstrumentJson).
RawScale rawScaleOfInstrumentFile(const std::string& path);

}  // namespace flexnav
