#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/files/atomic_file.h"

using namespace flexnav;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("flexnav_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST(AtomicFile, AnAbandonedWriteLeavesTheOldFileAndNoDebris) {
  const fs::path path = scratch("keep.txt");
  writeFileAtomically(path.string(), "good\n");
  {
    AtomicFile file(path.string());
    file.stream() << "half of a new";
    // no commit: as if an exception unwound past it
  }
  EXPECT_EQ(slurp(path), "good\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(path.parent_path())) entries += e.path() == path ? 0 : 1;
  EXPECT_EQ(entries, 0);
}

TEST(AtomicFile, CommitReplacesAndUnwritableFolderThrows) {
  const fs::path path = scratch("new.txt");
  writeFileAtomically(path.string(), "one");
  writeFileAtomically(path.string(), "two");
  EXPECT_EQ(slurp(path), "two");
  EXPECT_THROW(writeFileAtomically("/nonexistent-folder/x.txt", "x"), std::runtime_error);
}
