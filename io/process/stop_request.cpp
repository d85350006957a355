#include "io/process/stop_request.h"

#include <climits>
#include <csignal>
#include <cstring>

#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

namespace flexnav {

namespace {

constexpr int kBackstop_s = 1;  // the longest a stop may take
constexpr int kSlots = 64;      // temporaries open at once: a run has a few
constexpr int kChildEndPolls = 40;  // 5 ms each

enum SlotState : int { kFree, kWriting, kReady };

struct CleanupSlot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<pid_t> g_child{0};
CleanupSlot g_slots[kSlots];

const char* stopLine(int signal) {
  return signal == SIGINT ? "flexnav: error: stopped by SIGINT\n" : "flexnav: error: stopped by SIGTERM\n";
}

// Only async-signal-safe calls from here on (signal-safety(7)).
[[noreturn]] void backstop(int signal) {
  for (CleanupSlot& slot : g_slots)
    if (slot.state.load() == kReady) ::unlink(slot.path);
  if (const pid_t child = g_child.load(); child > 0) {
    ::kill(child, SIGTERM);
    for (int i = 0; i < kChildEndPolls && ::waitpid(child, nullptr, WNOHANG) == 0; ++i) {
      const timespec poll{0, 5'000'000};  // it ends in a few ms: gone before we are
      ::nanosleep(&poll, nullptr);
    }
  }
  const char* line = stopLine(signal);
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line, std::strlen(line));
  ::_exit(128 + signal);
}

extern "C" void onStopSignal(int signal) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, signal)) backstop(g_signal.load());  // a second signal: now
  g_stop.store(true);
  ::alarm(kBackstop_s);
}

extern "C" void onBackstopAlarm(int) { backstop(g_signal.load()); }

// A signal ignored from the start stays ignored: a background job of a shell without job control
// (or under nohup) is not to be stopped by the terminal's Ctrl-C.
void handle(int signal, void (*handler)(int)) {
  struct sigaction before {};
  if (::sigaction(signal, nullptr, &before) == 0 && before.sa_handler == SIG_IGN && signal != SIGALRM) return;
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(signal, &action, nullptr);
}

}  // namespace

StopRequested::StopRequested(int signal)
    : std::runtime_error(signal == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"), signal_(signal) {}

void installStopHandlers() {
  static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
                "the handlers need lock-free atomics");
  handle(SIGINT, onStopSignal);
  handle(SIGTERM, onStopSignal);
  handle(SIGALRM, onBackstopAlarm);
}

void cancelStopBackstop() { ::alarm(0); }

const std::atomic<bool>& stopFlag() { return g_stop; }

int stopSignal() { return g_signal.load(); }

void throwIfStopRequested() {
  if (g_stop.load()) throw StopRequested(g_signal.load());
}

StopCleanup::StopCleanup(const std::string& path) {
  if (path.size() >= PATH_MAX) return;
  for (int i = 0; i < kSlots; ++i) {
    int free = kFree;
    if (!g_slots[i].state.compare_exchange_strong(free, kWriting)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kReady);
    slot_ = i;
    return;
  }
}

StopCleanup::~StopCleanup() { release(); }

void StopCleanup::release() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree);
  slot_ = -1;
}

void setStopChild(pid_t pid) { g_child.store(pid); }

}  // namespace flexnav
