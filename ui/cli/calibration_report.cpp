#include "ui/cli/calibration_report.h"

#include "io/files/text_format.h"

namespace flexnav {

void printTriadSummary(std::ostream& out, const TriadCalibrationReport& r) {
  const auto& c = r.calibration;
  out << formatted("%s model: relative norm spread %.3f %% -> %.3f %% over %d samples used of %d "
              "(algebraic seed %.3f %%; all valid samples %.3f %%), %s in %d iterations\n",
              toString(c.model).c_str(), 100 * r.rms_norm_error_rel_raw, 100 * r.rms_norm_error_rel,
              r.samples_used, r.samples_total, 100 * r.algebraic_rms_norm_error_rel,
              100 * r.rms_norm_error_rel_all, r.converged ? "converged" : "NOT converged", r.iterations);
  out << formatted("offset %.6g %.6g %.6g, reference norm %.6g\n", c.offset.x(), c.offset.y(), c.offset.z(), c.reference_norm);
  for (const auto& w : r.warnings) out << "warning: " << w << "\n";
}

void printGyroSummary(std::ostream& out, const GyroBiasEstimate& b) {
  out << formatted("gyroscope bias %.6f %.6f %.6f rad/s (+- %.2g %.2g %.2g, 1 sigma) from %d still samples\n",
              b.bias_radps.x(), b.bias_radps.y(), b.bias_radps.z(), b.std_error_radps.x(), b.std_error_radps.y(),
              b.std_error_radps.z(), b.still_samples);
}

void printChainSummary(std::ostream& out, const std::vector<SensorCalibrationReport>& reports) {
  out << "sensor  accel spread %   mag spread %   field uT   dip deg (std)    mag-accel deg   gyro bias deg/s   "
         "gyro turns: misfit deg   warnings\n";
  for (const auto& r : reports) {
    const GyroAlignment& g = r.gyro_alignment;
    const std::string turns = g.fitted ? formatted("%3d: %5.2f -> %4.2f", g.turns, g.misfit_before_deg, g.misfit_after_deg)
                                       : formatted("%3d: not fitted", g.turns);
    out << formatted("%6d  %6.3f -> %5.3f   %5.2f -> %5.3f   %8.2f   %7.2f (%4.2f)   %13.2f   %15.3f   %22s   %zu\n", r.sensor,
                100 * r.accel.rms_norm_error_rel_raw, 100 * r.accel.rms_norm_error_rel, 100 * r.mag.rms_norm_error_rel_raw,
                100 * r.mag.rms_norm_error_rel, r.field_uT, r.dip_deg, r.dip_std_deg, r.mag_alignment_deg,
                biasMagnitude_degps(r.gyro), turns.c_str(), r.accel.warnings.size() + r.mag.warnings.size());
  }
}

}  // namespace flexnav
