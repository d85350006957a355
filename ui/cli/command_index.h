#pragma once
// The first screen of `flexnav --help`: one line a subcommand, grouped by the job it serves (as git,
// cmake and docker list theirs); each subcommand's whole description stays in `flexnav CMD --help`.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace flexnav {

struct CommandSummary {
  std::string name;
  std::string group;
  std::string summary;  // one line: what the subcommand does
};

/// Every subcommand in the order `flexnav --help` lists it, grouped.
const std::vector<CommandSummary>& commandIndex();

/// Lists `app`'s subcommands by commandIndex() in its --help. Throws std::logic_error for a
/// subcommand the index lacks, so a new one cannot go unlisted.
void applyCommandIndex(CLI::App& app);

}  // namespace flexnav
