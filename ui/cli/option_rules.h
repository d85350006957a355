#pragma once
// The rules every option of every subcommand follows, applied in one place:
// - a FLOAT option is a finite number. CLI11's Range and PositiveNumber compare, and NaN fails no
//   comparison, so `--seconds nan` once ran with no limit;
// - a value is never empty: `--loops-out ""` once ran and silently wrote no loops.
#include <CLI/CLI.hpp>

namespace flexnav {

/// Adds both checks to every option that takes a value, in `app` and all its subcommands.
void applyOptionRules(CLI::App& app);

}  // namespace flexnav
