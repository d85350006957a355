#include "io/files/output_lock.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace flexnav {

namespace {

// Whether `fd` is still the file at `path`: a holder that released the lock may have removed it
// between our open and our flock, and a lock on a removed file keeps nobody out.
bool stillAt(int fd, const std::string& path) {
  struct stat held {}, named {};
  return ::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
         held.st_ino == named.st_ino;
}

}  // namespace

OutputLock::OutputLock(const std::string& output_path) : lock_path_(output_path + ".lock"), cleanup_(lock_path_) {
  for (;;) {
    fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot write " + output_path + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      fd_ = -1;
      if (error == EWOULDBLOCK) throw std::runtime_error(output_path + ": another run is writing it (" + lock_path_ + ")");
      throw std::runtime_error("cannot lock " + lock_path_ + ": " + std::strerror(error));
    }
    if (stillAt(fd_, lock_path_)) return;
    ::close(fd_);  // removed under us: take the new one
  }
}

OutputLock::~OutputLock() {
  ::unlink(lock_path_.c_str());  // while still held, so that no one locks the file being removed
  ::close(fd_);
}

}  // namespace flexnav
