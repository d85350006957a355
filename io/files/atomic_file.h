#pragma once
// Writes a file so that readers see either the old file or the whole new one, never a partial
// one: the content goes to a temporary file beside the target and is renamed over it on commit().
// The temporary is registered with the stop backstop (io/process/stop_request.h) while it exists.
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "io/process/stop_request.h"

namespace flexnav {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  /// Flushes, checks for write errors and renames into place; throws std::runtime_error.
  void commit() {
    finish();
    place();
  }
  /// The two halves of commit(): flush, close and check; then rename into place.
  void finish();
  void place();

 private:
  std::string path_;
  std::string temp_path_;
  StopCleanup cleanup_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Several outputs of one run, written as one: each opens its temporary file when added (a path
/// that cannot be written fails before the run's work), and commitAll() places them only once
/// every one was written whole, so a failed run changes none of them.
class OutputFiles {
 public:
  AtomicFile& add(const std::string& path);
  void commitAll();

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

/// Creates `folder` (and parents) and checks that files can be written there, so a long job
/// fails before it starts rather than at its end. Throws std::runtime_error.
void prepareOutputFolder(const std::string& folder);

/// Convenience: write `content` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace flexnav
