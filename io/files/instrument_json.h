#pragma once
// Instrument config files (docs/architecture.md): name, length_mm, diameter_mm, sensors [{id, arc_mm,
// sensor_to_segment}], base {position_mm, orientation_wxyz}.
#include <string>

#include "core/common/instrument.h"

namespace flexnav {

/// Reads and validates; throws std::runtime_error "FILE: what is wrong".
InstrumentConfig readInstrumentJson(const std::string& path);
InstrumentConfig parseInstrumentJson(const std::string& text, const std::string& source_name);
std::string instrumentToJson(const InstrumentConfig& config);

}  // namespace flexnav
