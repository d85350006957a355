#include "core/shape/path_slip.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace flexnav {

namespace {

struct Registration {
  double shift_mm = 0.0;    // best shift from the last slip
  double confidence = 0.0;  // 0 (the lumen says nothing) to 1
};

}  // namespace

const std::vector<double>& PathSlip::update(const LumenAtlas& atlas, double depth_mm,
                                            const std::vector<double>& arcs_mm,
                                            const std::vector<Eigen::Vector3d>& tangents) {
  slips_.resize(arcs_mm.size(), 0.0);
  std::vector<Registration> seen(arcs_mm.size());
  const std::array<double, 5> probes{-2.0, -1.0, 0.0, 1.0, 2.0};
  for (size_t i = 0; i < arcs_mm.size(); ++i) {
    const double place = arcs_mm[i] + depth_mm - slips_[i];
    if (place < 0.0) continue;  // outside the patient: nothing to slip along
    std::array<double, 5> mismatch{};
    bool held = true;
    for (size_t k = 0; k < probes.size() && held; ++k) {
      const Eigen::Vector3d first = atlas.at(place - probes[k] * settings_.probe_mm);
      held = !first.isZero();
      mismatch[k] = 1.0 - first.dot(tangents[i]);
    }
    if (!held) continue;
    // Least-squares parabola over the probes (x = -2..2): curvature and vertex.
    double s0 = 0, s1 = 0, s2 = 0;
    for (size_t k = 0; k < probes.size(); ++k) {
      s0 += mismatch[k];
      s1 += probes[k] * mismatch[k];
      s2 += probes[k] * probes[k] * mismatch[k];
    }
    const double a = (s2 - 2.0 * s0) / 14.0;  // sum x^4 - (sum x^2)^2 / n = 34 - 20 = 14
    const double b = s1 / 10.0;
    const double curvature = a / (settings_.probe_mm * settings_.probe_mm);
    if (curvature <= 0.0) continue;
    seen[i].shift_mm = std::clamp(-b / (2.0 * a), -2.0, 2.0) * settings_.probe_mm;
    seen[i].confidence = std::min(1.0, curvature / settings_.confident_curvature);
  }
  for (size_t i = 0; i < slips_.size(); ++i)
    slips_[i] = std::clamp(slips_[i] + settings_.gain * seen[i].confidence * seen[i].shift_mm,
                           -settings_.max_slip_mm, settings_.max_slip_mm);
  // Along the shaft: each slip drawn toward its neighbours', the less the more it was seen.
  std::vector<double> smoothed = slips_;
  for (size_t i = 0; i < slips_.size(); ++i) {
    const bool outside = arcs_mm[i] + depth_mm < 0.0;
    if (outside) { smoothed[i] = 0.0; continue; }
    const double left = i > 0 ? slips_[i - 1] : slips_[i], right = i + 1 < slips_.size() ? slips_[i + 1] : slips_[i];
    const double pull = settings_.neighbour_weight * (1.0 - seen[i].confidence);
    smoothed[i] = (1.0 - pull) * slips_[i] + pull * 0.5 * (left + right);
  }
  slips_ = std::move(smoothed);
  return slips_;
}

}  // namespace flexnav
