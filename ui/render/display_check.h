#pragma once
// VTK on Debian renders through X11 only and aborts the process without a display. Programs that
// render call ensureDisplay() first: with no usable display it starts an X server of its own
// (Xvfb, as a child of this process) for the rest of the run, or throws a clear error when Xvfb
// is not installed. The server is this process's child, not its parent (as under xvfb-run), so
// a SIGTERM reaches the renderer, which stops, cleans up and ends the server.
namespace flexnav {

void ensureDisplay();
/// Ends the X server ensureDisplay() started, if it did (main, at the end of every run).
void endVirtualDisplay();

}  // namespace flexnav
