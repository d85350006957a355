#pragma once
// What turns a stream of raw frames into shapes: the instrument (geometry and base pose), its
// raw-count scale, the chain calibration (optional) and the shape settings; read from the files
// a user names or from the texts a recording's header carries.
#include <map>
#include <string>

#include "core/calibration/sensor_calibration.h"
#include "core/common/instrument.h"
#include "core/common/raw_counts.h"
#include "core/shape/shape_tracker.h"

namespace flexnav {

struct ChainShapeSetup {
  InstrumentConfig instrument;
  RawScale raw_scale;
  std::map<int, SensorCalibration> calibration;  // by sensor id; empty: samples used as scaled
  ShapePipelineSettings settings;
  std::string instrument_json;   // the texts, for a recording's header
  std::string calibration_json;  // empty: none
};

/// From the texts of an instrument config and a chain calibration (may be empty); errors are
/// std::runtime_error naming `instrument_source` or `calibration_source`.
ChainShapeSetup chainShapeSetupOf(const std::string& instrument_json, const std::string& instrument_source,
                                  const std::string& calibration_json, const std::string& calibration_source);

/// A calibration file's text; throws std::runtime_error "FILE: reason" (unreadable, empty).
std::string calibrationFileText(const std::string& path);

/// The same from files; `calibration_path` may be empty. Throws std::runtime_error "FILE: reason".
ChainShapeSetup readChainShapeSetup(const std::string& instrument_path, const std::string& calibration_path);

}  // namespace flexnav
