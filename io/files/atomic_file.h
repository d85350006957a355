#pragma once
// Writes a file so that readers see either the old file or the whole new one, never a partial
// one: the content goes to a temporary file beside the target and is renamed over it on commit().
#include <fstream>
#include <string>

namespace flexnav {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes, checks for write errors and renames into place; throws std::runtime_error.
  void commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Creates `folder` (and parents) and checks that files can be written there, so a long job
/// fails before it starts rather than at its end. Throws std::runtime_error.
void prepareOutputFolder(const std::string& folder);

/// Convenience: write `content` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace flexnav
