#include "io/files/sample_limits.h"

#include <cmath>
#include <stdexcept>

#include "io/files/text_format.h"

namespace flexnav {

namespace {

std::string where(const std::string& source, std::size_t row) { return source + ": row " + std::to_string(row + 1) + ": "; }

void checkVector(const Eigen::Vector3d& v, double bound, const char* what, const std::string& source, std::size_t row) {
  if (!v.allFinite()) throw std::runtime_error(where(source, row) + what + " is not a number");
  if (v.cwiseAbs().maxCoeff() > bound) throw std::runtime_error(where(source, row) + formatted("%s is beyond %g", what, bound));
}

}  // namespace

void checkSampleRow(const ImuSample& s, const std::string& source, std::size_t row, bool field_may_be_missing) {
  if (!std::isfinite(s.t_s)) throw std::runtime_error(where(source, row) + "time is not a number");
  if (std::abs(s.t_s) > kMaxTimeS) throw std::runtime_error(where(source, row) + formatted("time is beyond %g s", kMaxTimeS));
  checkVector(s.accel_mps2, kMaxAccelMps2, "acceleration (m/s^2)", source, row);
  checkVector(s.gyro_radps, kMaxGyroRadps, "rotation rate (rad/s)", source, row);
  if (field_may_be_missing && s.mag_uT.hasNaN()) return;
  checkVector(s.mag_uT, kMaxFieldUt, "magnetic field (uT)", source, row);
}

void checkTriadRow(const Eigen::Vector3d& triad, const std::string& source, std::size_t row) {
  checkVector(triad, kMaxTriadValue, "a value", source, row);
}

}  // namespace flexnav
