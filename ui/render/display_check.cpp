#include "ui/render/display_check.h"

#include <X11/Xlib.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/random.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "io/process/stop_request.h"

namespace flexnav {

namespace {

constexpr int kServerStart_ms = 10000;  // Xvfb is up in well under a second
constexpr int kServerEnd_ms = 2000;     // then SIGKILL

struct VirtualDisplay {
  pid_t pid = 0;
  std::string auth_path;
  std::unique_ptr<StopCleanup> auth_cleanup;
};

VirtualDisplay g_display;

bool displayUsable() {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) return false;
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  XCloseDisplay(display);
  return true;
}

void putCounted(std::string& out, const std::string& bytes) {
  out += static_cast<char>(bytes.size() >> 8);
  out += static_cast<char>(bytes.size() & 0xFF);
  out += bytes;
}

// An Xauthority file (libXau's format) of one MIT-MAGIC-COOKIE-1 for any host and display
// (FamilyWild, empty address and number): the server reads it with -auth, Xlib with XAUTHORITY,
// so only this process and its children can use the server.
std::string writeCookieFile() {
  std::string cookie(16, '\0');
  if (::getrandom(cookie.data(), cookie.size(), 0) != static_cast<ssize_t>(cookie.size()))
    throw std::runtime_error("cannot make an X authority cookie");
  std::string entry = {static_cast<char>(0xFF), static_cast<char>(0xFF)};  // FamilyWild
  putCounted(entry, "");
  putCounted(entry, "");
  putCounted(entry, "MIT-MAGIC-COOKIE-1");
  putCounted(entry, cookie);
  char path[] = "/tmp/flexnav-xauth.XXXXXX";
  const int fd = ::mkstemp(path);  // mode 0600
  if (fd < 0) throw std::runtime_error("cannot write an X authority file in /tmp");
  const bool written = ::write(fd, entry.data(), entry.size()) == static_cast<ssize_t>(entry.size());
  ::close(fd);
  if (!written) {
    ::unlink(path);
    throw std::runtime_error("cannot write an X authority file in /tmp");
  }
  return path;
}

// The child's side of fork(): only async-signal-safe calls until exec.
[[noreturn]] void execServer(pid_t parent, int display_fd, std::vector<char*>& args) {
  ::setpgid(0, 0);                      // not in the terminal's group: a Ctrl-C reaches flexnav, which ends it
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);   // and it ends with flexnav, even a flexnav killed outright
  if (::getppid() != parent) ::_exit(1);
  ::fcntl(display_fd, F_SETFD, 0);      // kept across exec
  const int null = ::open("/dev/null", O_RDWR);
  for (int fd : {0, 1, 2}) ::dup2(null, fd);  // its warnings (xkbcomp, /tmp/.X11-unix) are noise here
  ::execvp(args[0], args.data());
  ::_exit(127);
}

// The display number the server writes to -displayfd once it listens; -1 when it did not start.
int readDisplayNumber(int fd) {
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kServerStart_ms);
  while (text.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char buffer[32];
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) break;  // it exited
    text.append(buffer, static_cast<size_t>(n));
  }
  if (text.find('\n') == std::string::npos) return -1;
  return std::atoi(text.c_str());
}

void startServer() {
  g_display.auth_path = writeCookieFile();
  g_display.auth_cleanup = std::make_unique<StopCleanup>(g_display.auth_path);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot start Xvfb (pipe)");
  const std::string fd_text = std::to_string(fds[1]);
  std::vector<std::string> words = {"Xvfb", "-displayfd", fd_text, "-screen", "0", "1920x1080x24",
                                    "-nolisten", "tcp", "-noreset", "-auth", g_display.auth_path};
  std::vector<char*> args;
  for (std::string& w : words) args.push_back(w.data());
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) execServer(parent, fds[1], args);
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    throw std::runtime_error("cannot start Xvfb (fork)");
  }
  g_display.pid = pid;
  setStopChild(pid);
  const int number = readDisplayNumber(fds[0]);
  ::close(fds[0]);
  if (number < 0) throw std::runtime_error("Xvfb did not start (is xvfb installed? apt-get install xvfb)");
  ::setenv("DISPLAY", (":" + std::to_string(number)).c_str(), 1);
  ::setenv("XAUTHORITY", g_display.auth_path.c_str(), 1);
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

}  // namespace

void ensureDisplay() {
  if (g_display.pid > 0 || displayUsable()) return;
  if (!onPath("Xvfb"))
    throw std::runtime_error("no X display to render with: install xvfb (apt-get install xvfb) or set DISPLAY");
  startServer();
}

void endVirtualDisplay() {
  if (g_display.pid > 0) {
    ::kill(g_display.pid, SIGTERM);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kServerEnd_ms);
    while (::waitpid(g_display.pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(g_display.pid, SIGKILL);
        ::waitpid(g_display.pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    setStopChild(0);
    g_display.pid = 0;
  }
  if (!g_display.auth_path.empty()) ::unlink(g_display.auth_path.c_str());
  g_display.auth_path.clear();
  g_display.auth_cleanup.reset();
}

}  // namespace flexnav
