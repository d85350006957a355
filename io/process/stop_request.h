#pragma once
// One process-wide stop, asked for by SIGINT or SIGTERM. The handler only sets a flag; the long
// loops poll it where they report progress and unwind (StopRequested), so destructors remove the
// run's temporary files. Should a loop not look in time, the handler's backstop, a second after
// the signal (or at a second signal), removes the registered temporaries, ends the registered
// child processes (the X server) and exits 128 + the signal: a stop takes a second at most.
#include <atomic>
#include <stdexcept>
#include <string>

#include <sys/types.h>

namespace flexnav {

/// Thrown by throwIfStopRequested(); main() prints it as one line and exits 128 + signal().
class StopRequested : public std::runtime_error {
 public:
  explicit StopRequested(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT and SIGTERM handlers (main, once), but for a signal ignored from the start.
void installStopHandlers();
/// Set by the handlers; commands that end on a signal as their normal stop (record) wait on it.
const std::atomic<bool>& stopFlag();
/// The signal that asked to stop, 0 while none did.
int stopSignal();
void throwIfStopRequested();
/// main, once the run has unwound: its own cleanup is done, the backstop is not needed.
void cancelStopBackstop();

/// A path the backstop unlinks (the handler cannot run destructors): registered while it is a
/// temporary, unregistered once it is renamed into place or removed. Paths up to PATH_MAX.
class StopCleanup {
 public:
  explicit StopCleanup(const std::string& path);
  ~StopCleanup();
  StopCleanup(const StopCleanup&) = delete;
  StopCleanup& operator=(const StopCleanup&) = delete;
  void release();  // the path is no temporary any more

 private:
  int slot_ = -1;  // -1: the table was full, or released
};

/// A child process the backstop sends SIGTERM (pid 0: none any more).
void setStopChild(pid_t pid);

}  // namespace flexnav
