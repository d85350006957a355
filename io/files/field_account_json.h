#pragma once
// A sensor's field account (core/orientation/field_account.h) as the summaries' "field" entry:
// {"verdict": "dead", "total_s": 30.0, "without_heading_s": 26.1, "without_heading_share": 0.87,
//  "seconds": {"world": 3.9, "world_offset": 0, ..., "saturated": 0}, "offset_uT": [x, y, z]}.
#include <nlohmann/json.hpp>

#include "core/orientation/field_account.h"

namespace flexnav {

nlohmann::json fieldAccountJson(const FieldAccount& account);

}  // namespace flexnav
