#include "io/live/chain_shape_setup.h"

#include <stdexcept>

#include "io/files/calibration_json.h"
#include "io/files/input_paths.h"
#include "io/files/instrument_json.h"
#include "io/files/raw_scale_json.h"

namespace flexnav {

ChainShapeSetup chainShapeSetupOf(const std::string& instrument_json, const std::string& instrument_source,
                                  const std::string& calibration_json, const std::string& calibration_source) {
  ChainShapeSetup setup;
  setup.instrument = parseInstrumentJson(instrument_json, instrument_source);
  setup.raw_scale = rawScaleOfInstrument(instrument_json, instrument_source).scale;
  if (!calibration_json.empty()) setup.calibration = parseChainCalibration(calibration_json, calibration_source);
  for (const SensorMount& sensor : setup.instrument.sensors)
    if (!setup.calibration.empty() && !setup.calibration.count(sensor.id))
      throw std::runtime_error(calibration_source + ": no calibration for sensor " + std::to_string(sensor.id));
  setup.instrument_json = instrument_json;
  setup.calibration_json = calibration_json;
  return setup;
}

std::string calibrationFileText(const std::string& path) {
  const std::string text = fileText(path, "calibration");
  // An empty text means "no calibration" to chainShapeSetupOf: a file named must hold one.
  if (text.empty()) throw std::runtime_error(path + ": an empty file, not a chain calibration (flexnav calibrate --chain)");
  return text;
}

ChainShapeSetup readChainShapeSetup(const std::string& instrument_path, const std::string& calibration_path) {
  if (instrument_path.empty()) throw std::runtime_error("no instrument config given");
  const std::string instrument = fileText(instrument_path, "instrument config");
  const std::string calibration = calibration_path.empty() ? "" : calibrationFileText(calibration_path);
  return chainShapeSetupOf(instrument, instrument_path, calibration, calibration_path);
}

}  // namespace flexnav
