#pragma once
// A progress line on stderr for long work, only when stderr is a terminal (logs stay clean); the
// long loops report progress often, so this is also where they notice a stop (SIGINT, SIGTERM).
#include <functional>

namespace flexnav {

/// "LABEL  42%" redrawn in place when stderr is a terminal; throws StopRequested on a stop.
std::function<void(double)> terminalProgress(const char* label);

}  // namespace flexnav
