#include "io/igtl/igtl_drops_json.h"

namespace flexnav {

nlohmann::json igtlDropsJson(const IgtlDropCounts& drops) {
  return {{"bad_header", drops.bad_header}, {"bad_body_size", drops.bad_body_size}, {"bad_body", drops.bad_body},
          {"crc_errors", drops.crc_errors}};
}

}  // namespace flexnav
