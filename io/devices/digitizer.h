#pragma once
// A 3D digitizer (or any point source) sending one point per line: `label,x,y,z` or `x,y,z`
// (mm; unlabelled points become P1, P2, ...). Blank lines and '#' comments are skipped; a
// malformed line is counted and skipped, as a stylus can glitch mid-procedure. A label sent
// again replaces its earlier point (a fiducial touched again to correct it).
#include <string>

#include "io/files/fiducials.h"
#include "io/transport/line_source.h"

namespace flexnav {

struct DigitizedPoints {
  FiducialSet points;
  int malformed_lines = 0;
  int touched_again = 0;  // points that replaced an earlier one of the same label
};

/// Reads until `count` points (0: no limit), the end of the stream, or `idle_timeout_s`
/// without a line.
DigitizedPoints readDigitizer(LineSource& source, int count, double idle_timeout_s);

}  // namespace flexnav
