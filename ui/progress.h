#pragma once
// A progress line on stderr for long work, only when stderr is a terminal (logs stay clean).
#include <functional>

namespace flexnav {

/// "LABEL  42%" redrawn in place; an empty function when stderr is not a terminal.
std::function<void(double)> terminalProgress(const char* label);

}  // namespace flexnav
