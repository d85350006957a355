#pragma once
// What a user is told about the shapes' quality (core/shape/shape_quality.h): nothing when every
// shape is trusted, else one warning line with how many are not, from when, why and how far off.
#include <string>
#include <vector>

#include "core/shape/shape_tracker.h"

namespace flexnav {

struct ShapeTrustSummary {
  size_t shapes = 0, untrusted = 0;
  double first_untrusted_s = 0.0;
  double worst_tip_sigma_mm = 0.0;  // the largest estimated tip error of the untrusted shapes
  unsigned doubts = 0;              // every doubt seen
};

ShapeTrustSummary summarizeTrust(const std::vector<TimedShape>& shapes);

/// "warning: 120 of 171 shapes are not to be trusted (from 4.1 s; the tip up to 80 mm off by their
/// own estimate): a gyroscope at its range's end\n", or "" when all are trusted.
std::string untrustedShapesWarning(const std::vector<TimedShape>& shapes);

/// Over a tenth of the shapes not to be trusted, for another doubt than a loop forming (which a
/// procedure explains): the run itself is wrong (too fast for the gyroscopes, uncalibrated).
bool untrustedBeyondLoops(const ShapeTrustSummary& summary);

/// One shape's quality in a line, as OpenIGTLink's STATUS and the rendered caption tell it:
/// "tip sigma 3.1 mm", or "NOT TRUSTED: tip sigma 80 mm: a gyroscope at its range's end"
/// ("tip sigma unknown" where the method has no estimate).
std::string describeQuality(const ShapeQuality& quality);

}  // namespace flexnav
