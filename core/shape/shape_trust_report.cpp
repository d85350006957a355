#include "core/shape/shape_trust_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flexnav {

ShapeTrustSummary summarizeTrust(const std::vector<TimedShape>& shapes) {
  ShapeTrustSummary s;
  s.shapes = shapes.size();
  for (const TimedShape& shape : shapes) {
    if (shape.quality.trusted) continue;
    if (s.untrusted++ == 0) s.first_untrusted_s = shape.t_s;
    s.worst_tip_sigma_mm = std::max(s.worst_tip_sigma_mm, shape.quality.tip_error_mm);
    s.doubts |= shape.quality.doubts;
  }
  return s;
}

std::string untrustedShapesWarning(const std::vector<TimedShape>& shapes) {
  const ShapeTrustSummary s = summarizeTrust(shapes);
  if (s.untrusted == 0) return "";
  char text[256];
  std::snprintf(text, sizeof text,
                "warning: %zu of %zu shapes are not to be trusted (from %.1f s; the tip up to %.0f mm off by their own "
                "estimate)",
                s.untrusted, s.shapes, s.first_untrusted_s, s.worst_tip_sigma_mm);
  const std::string why = describeDoubts(s.doubts);
  return std::string(text) + (why.empty() ? "" : ": " + why) + "\n";
}

bool untrustedBeyondLoops(const ShapeTrustSummary& summary) {
  return summary.untrusted * 10 > summary.shapes && (summary.doubts & ~static_cast<unsigned>(kDoubtLoopForming));
}

std::string describeQuality(const ShapeQuality& quality) {
  char sigma[64];
  if (std::isfinite(quality.tip_error_mm))
    std::snprintf(sigma, sizeof sigma, "tip sigma %.*f mm", quality.tip_error_mm < 10.0 ? 1 : 0, quality.tip_error_mm);
  else
    std::snprintf(sigma, sizeof sigma, "tip sigma unknown");
  if (quality.trusted) return sigma;
  const std::string why = describeDoubts(quality.doubts);
  return "NOT TRUSTED: " + std::string(sigma) + (why.empty() ? "" : ": " + why);
}

}  // namespace flexnav
