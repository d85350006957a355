#include "io/files/field_account_json.h"

#include "core/orientation/field_report.h"
#include "io/files/eigen_json.h"

namespace flexnav {

nlohmann::json fieldAccountJson(const FieldAccount& account) {
  nlohmann::json seconds = nlohmann::json::object();
  for (int i = 0; i < kFieldUses; ++i) seconds[fieldUseName(static_cast<FieldUse>(i))] = account.seconds(static_cast<FieldUse>(i));
  return {{"verdict", fieldVerdict(account)},
          {"total_s", account.total_s()},
          {"without_heading_s", account.withoutHeading_s()},
          {"without_heading_share", account.withoutHeadingShare()},
          {"seconds", seconds},
          {"offset_uT", vectorJson(account.offset_uT())}};
}

}  // namespace flexnav
