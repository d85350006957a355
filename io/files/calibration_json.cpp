#include "io/files/calibration_json.h"

#include <ctime>
#include <fstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "io/files/bounded_json.h"
#include "io/files/eigen_json.h"
#include "io/files/input_paths.h"

namespace flexnav {

namespace {

using nlohmann::json;

EllipsoidCalibration triadFrom(const json& j) {
  EllipsoidCalibration c;
  c.model = ellipsoidModelFromString(j.at("model").get<std::string>());
  c.offset = vectorFromJson(j.at("offset"), "offset");
  c.matrix = matrixFromJson(j.at("matrix"), "matrix");
  c.reference_norm = j.at("reference_norm").get<double>();
  if (!c.offset.allFinite() || !c.matrix.allFinite() || std::abs(c.matrix.determinant()) < 1e-300)
    throw std::invalid_argument("offset or matrix is not usable (non-finite or singular)");
  return c;
}

// A chain file's gyroscope matrix (older files have none: the identity stays).
Eigen::Matrix3d gyroMatrixFrom(const json& m) {
  const Eigen::Matrix3d g = matrixFromJson(m, "gyro matrix");
  if (!g.allFinite() || std::abs(g.determinant()) < 1e-300) throw std::invalid_argument("'gyro' 'matrix' is not usable (non-finite or singular)");
  return g;
}

json readJsonFile(const std::string& path) {
  std::ifstream in = openInput(path);
  return parseJson(in);
}

}  // namespace

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

json triadCalibrationJson(const TriadCalibrationReport& r) {
  const EllipsoidCalibration& c = r.calibration;
  return {{"model", toString(c.model)},
          {"offset", vectorJson(c.offset)},
          {"matrix", matrixJson(c.matrix)},
          {"reference_norm", c.reference_norm},
          {"rms_norm_error_rel", r.rms_norm_error_rel},
          {"rms_norm_error_rel_raw", r.rms_norm_error_rel_raw},
          {"rms_norm_error_rel_all", r.rms_norm_error_rel_all},
          {"algebraic_rms_norm_error_rel", r.algebraic_rms_norm_error_rel},
          {"samples_total", r.samples_total},
          {"samples_used", r.samples_used},
          {"saturated_dropped", r.saturated_dropped},
          {"moving_dropped", r.moving_dropped},
          {"converged", r.converged},
          {"iterations", r.iterations},
          {"warnings", r.warnings},
          {"date", utcNow()}};
}

json gyroBiasJson(const GyroBiasEstimate& e) {
  return {{"bias", vectorJson(e.bias_radps)},
          {"bias_std_error", vectorJson(e.std_error_radps)},
          {"noise", vectorJson(e.noise_radps)},
          {"still_samples", e.still_samples},
          {"units", "rad/s"},
          {"date", utcNow()}};
}

EllipsoidCalibration readTriadCalibration(const std::string& path) {
  try {
    return triadFrom(readJsonFile(path));
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + jsonReason(e));
  }
}

namespace {

std::map<int, SensorCalibration> chainCalibrationFrom(const json& j) {
  std::map<int, SensorCalibration> chain;
  for (const json& s : j.at("sensors")) {
    SensorCalibration c;
    c.accel = triadFrom(s.at("accel"));
    c.mag = triadFrom(s.at("mag"));
    c.gyro_bias_radps = vectorFromJson(s.at("gyro").at("bias"), "bias");
    if (s.at("gyro").contains("matrix")) c.gyro_matrix = gyroMatrixFrom(s.at("gyro").at("matrix"));
    chain[s.at("id").get<int>()] = c;
  }
  if (chain.empty()) throw std::invalid_argument("no sensors");
  return chain;
}

}  // namespace

std::map<int, SensorCalibration> readChainCalibration(const std::string& path) {
  try {
    return chainCalibrationFrom(readJsonFile(path));
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + jsonReason(e));
  }
}

std::map<int, SensorCalibration> parseChainCalibration(const std::string& text, const std::string& source) {
  try {
    return chainCalibrationFrom(parseJson(text));
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": " + jsonReason(e));
  }
}

nlohmann::json chainCalibrationJson(const std::vector<SensorCalibrationReport>& reports, const std::string& input,
                                    double gravity_mps2) {
  nlohmann::json sensors = nlohmann::json::array();
  for (const SensorCalibrationReport& r : reports) {
    nlohmann::json mag = triadCalibrationJson(r.mag);
    mag["field_magnitude"] = r.field_uT;
    mag["dip_deg"] = r.dip_deg;
    mag["dip_std_deg"] = r.dip_std_deg;
    mag["alignment_to_accel_deg"] = r.mag_alignment_deg;
    nlohmann::json gyro = gyroBiasJson(r.gyro);
    gyro["matrix"] = matrixJson(r.gyro_alignment.matrix);
    gyro["alignment"] = {{"fitted", r.gyro_alignment.fitted},
                         {"turns", r.gyro_alignment.turns},
                         {"turns_dropped", r.gyro_alignment.turns_dropped},
                         {"rotation_deg", r.gyro_alignment.rotation_deg},
                         {"max_scale_error", r.gyro_alignment.max_scale_error},
                         {"turn_misfit_before_deg", r.gyro_alignment.misfit_before_deg},
                         {"turn_misfit_after_deg", r.gyro_alignment.misfit_after_deg}};
    sensors.push_back({{"id", r.sensor}, {"accel", triadCalibrationJson(r.accel)}, {"gyro", gyro}, {"mag", mag}});
  }
  return {{"input", input}, {"date", utcNow()}, {"gravity_mps2", gravity_mps2}, {"sensors", sensors}};
}

}  // namespace flexnav
