#include "ui/display_check.h"

#include <X11/Xlib.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexnav {

namespace {

bool displayUsable() {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) return false;
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  XCloseDisplay(display);
  return true;
}

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string dirs = path;
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

int g_argc = 0;
char** g_argv = nullptr;

}  // namespace

void rememberArguments(int argc, char** argv) {
  g_argc = argc;
  g_argv = argv;
}

void ensureDisplay() {
  if (displayUsable()) return;
  if (std::getenv("FLEXNAV_UNDER_XVFB") || !onPath("xvfb-run"))
    throw std::runtime_error("no X display to render with: install xvfb and xauth "
                             "(apt-get install xvfb xauth) or run under 'xvfb-run -a'");
  ::setenv("FLEXNAV_UNDER_XVFB", "1", 1);
  std::vector<std::string> args = {"xvfb-run", "-a", "-s", "-screen 0 1920x1080x24 -noreset", "/proc/self/exe"};
  for (int i = 1; i < g_argc; ++i) args.emplace_back(g_argv[i]);
  std::vector<char*> raw;
  for (auto& a : args) raw.push_back(a.data());
  raw.push_back(nullptr);
  // /proc/self/exe is resolved by xvfb-run's child, so pass our real path instead.
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot find the flexnav executable to re-run under xvfb-run");
  self[n] = '\0';
  raw[4] = self;
  ::execvp("xvfb-run", raw.data());
  throw std::runtime_error("failed to start xvfb-run");
}

}  // namespace flexnav
