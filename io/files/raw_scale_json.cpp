#include "io/files/raw_scale_json.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/files/bounded_json.h"

namespace flexnav {

InstrumentRawScale rawScaleOfInstrument(const std::string& instrument_json, const std::string& source) {
  InstrumentRawScale result{RawScale::icm20948(), false};
  nlohmann::json j;
  if (!tryParseJson(instrument_json, j)) throw std::runtime_error(source + ": instrument config is not JSON");
  if (!j.contains("raw_scale")) return result;
  try {
    const nlohmann::json& r = j.at("raw_scale");
    result.scale = {r.at("accel_mps2_per_count").get<double>(), r.at("gyro_radps_per_count").get<double>(),
                    r.at("mag_uT_per_count").get<double>()};
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": instrument raw_scale: " + jsonReason(e));
  }
  if (!(result.scale.accel_mps2_per_count > 0 && result.scale.gyro_radps_per_count > 0 && result.scale.mag_uT_per_count > 0))
    throw std::runtime_error(source + ": instrument raw_scale factors must be positive");
  result.from_config = true;
  return result;
}

RawScale rawScaleOfInstrumentFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(path + ": cannot read the instrument config");
  return rawScaleOfInstrument(text.str(), path).scale;
}

}  // namespace flexnav
