#include "io/files/instrument_json.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/files/bounded_json.h"
#include "io/files/eigen_json.h"
#include "io/files/input_paths.h"

namespace flexnav {

namespace {

using nlohmann::json;

Eigen::Quaterniond quaternionFrom(const json& wxyz, const std::string& what) {
  if (!wxyz.is_array() || wxyz.size() != 4) throw std::invalid_argument(what + " must be [w, x, y, z]");
  return Eigen::Quaterniond(wxyz[0].get<double>(), wxyz[1].get<double>(), wxyz[2].get<double>(),
                            wxyz[3].get<double>());
}

json quaternionJson(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

InstrumentConfig fromJson(const json& j) {
  InstrumentConfig config;
  for (const char* key : {"name", "length_mm", "diameter_mm", "sensors"})
    if (!j.contains(key)) throw std::invalid_argument(std::string("missing field '") + key + "'");
  config.name = j.at("name").get<std::string>();
  config.length_mm = j.at("length_mm").get<double>();
  config.diameter_mm = j.at("diameter_mm").get<double>();
  if (!j.at("sensors").is_array()) throw std::invalid_argument("'sensors' must be an array");
  for (const json& s : j.at("sensors")) {
    if (!s.contains("id") || !s.contains("arc_mm"))
      throw std::invalid_argument("every sensor needs 'id' and 'arc_mm'");
    SensorMount mount;
    mount.id = s.at("id").get<int>();
    mount.arc_mm = s.at("arc_mm").get<double>();
    if (s.contains("sensor_to_segment"))
      mount.sensor_to_segment = quaternionFrom(s.at("sensor_to_segment"),
                                               "sensor " + std::to_string(mount.id) + " sensor_to_segment");
    config.sensors.push_back(mount);
  }
  if (j.contains("base")) {
    const json& base = j.at("base");
    if (base.contains("position_mm")) config.base.position_mm = vectorFromJson(base.at("position_mm"), "base position_mm");
    if (base.contains("orientation_wxyz"))
      config.base.orientation = quaternionFrom(base.at("orientation_wxyz"), "base orientation_wxyz");
  }
  validateInstrument(config);
  config.base.orientation.normalize();
  for (auto& s : config.sensors) s.sensor_to_segment.normalize();
  return config;
}

}  // namespace

InstrumentConfig parseInstrumentJson(const std::string& text, const std::string& source_name) {
  try {
    return fromJson(parseJson(text));
  } catch (const std::exception& e) {
    throw std::runtime_error(source_name + ": " + jsonReason(e));
  }
}

InstrumentConfig readInstrumentJson(const std::string& path) {
  return parseInstrumentJson(fileText(path), path);
}

std::string instrumentToJson(const InstrumentConfig& config) {
  json sensors = json::array();
  for (const auto& s : config.sensors)
    sensors.push_back({{"id", s.id}, {"arc_mm", s.arc_mm},
                       {"sensor_to_segment", quaternionJson(s.sensor_to_segment)}});
  const Eigen::Vector3d& p = config.base.position_mm;
  json j = {{"name", config.name},
            {"length_mm", config.length_mm},
            {"diameter_mm", config.diameter_mm},
            {"sensors", sensors},
            {"base", {{"position_mm", {p.x(), p.y(), p.z()}},
                      {"orientation_wxyz", quaternionJson(config.base.orientation)}}}};
  return j.dump(2) + "\n";
}

}  // namespace flexnav
