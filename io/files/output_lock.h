#pragma once
// One writer at a time for an output: two `record` runs given one --out would each write their
// recording and the later rename would silently drop the first. The lock is an advisory flock(2)
// on a lock file beside the output (NAME.lock), which the kernel releases when the process ends,
// however it ends; the file is removed when the lock is released.
#include <string>

#include "io/process/stop_request.h"

namespace flexnav {

class OutputLock {
 public:
  /// Takes the lock at once or throws std::runtime_error "OUT: another run is writing it (NAME.lock)".
  explicit OutputLock(const std::string& output_path);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& lockPath() const { return lock_path_; }

 private:
  std::string lock_path_;
  StopCleanup cleanup_;  // a stop's backstop removes it too
  int fd_ = -1;
};

}  // namespace flexnav
