#pragma once
// A peer's bad messages by reason (io/igtl/igtl_message_reader.h), for the commands' JSON summaries.
#include <nlohmann/json.hpp>

#include "io/igtl/igtl_message_reader.h"

namespace flexnav {

/// {"bad_header": N, "bad_body_size": N, "bad_body": N, "crc_errors": N}
nlohmann::json igtlDropsJson(const IgtlDropCounts& drops);

}  // namespace flexnav
