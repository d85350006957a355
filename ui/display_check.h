#pragma once
// VTK on Debian renders through X11 only and aborts the process without a display. Programs that
// render call ensureDisplay() first: with no usable display it re-runs the program under
// `xvfb-run -a`, or throws a clear error when xvfb-run is not installed.
namespace flexnav {

/// Called once from main, so ensureDisplay() can re-run the same command line.
void rememberArguments(int argc, char** argv);
void ensureDisplay();

}  // namespace flexnav
