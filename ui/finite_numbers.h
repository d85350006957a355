#pragma once
// One rule for numeric options: every FLOAT option of every subcommand must be a finite number.
// CLI11's Range and PositiveNumber compare, and NaN fails no comparison, so `--seconds nan` once
// ran with no limit; checking here covers the options that have no range at all too.
#include <CLI/CLI.hpp>

namespace flexnav {

/// Adds the check to every option whose type is FLOAT, in `app` and all its subcommands.
void requireFiniteNumbers(CLI::App& app);

}  // namespace flexnav
