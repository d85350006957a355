#include "ui/cli/option_rules.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace flexnav {

namespace {

std::string notFinite(std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(value)) return "expected a finite number, got '" + text + "'";
  return "";  // the option's own conversion reports anything else
}

std::string empty(std::string& text) { return text.empty() ? "expected a value, got an empty one" : ""; }

}  // namespace

void applyOptionRules(CLI::App& app) {
  const CLI::Validator finite(notFinite, "", "FINITE");
  const CLI::Validator not_empty(empty, "", "NONEMPTY");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0) continue;  // a flag
    option->check(not_empty);
    if (option->get_type_name().rfind("FLOAT", 0) == 0) option->check(finite);
  }
  for (CLI::App* sub : app.get_subcommands({})) applyOptionRules(*sub);
}

}  // namespace flexnav
