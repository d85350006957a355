#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/files/atomic_file.h"
#include "io/files/csv_table.h"
#include "io/files/input_paths.h"
#include "io/process/stop_request.h"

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

TEST(InputGuard, AnOutputNeverReplacesAnInputOfTheSameRun) {
  const fs::path input = scratch("table.csv");
  writeFileAtomically(input.string(), "a,b\n1,2\n");
  guardInputs(true);
  CsvTable::read(input.string());
  // The same file, by its name or another: refused before anything is written.
  for (const fs::path& same : {input, input.parent_path() / "." / input.filename()}) {
    try {
      AtomicFile out(same.string());
      FAIL() << "no error for " << same;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("is also this run's input"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(slurp(input), "a,b\n1,2\n");
  EXPECT_NO_THROW(writeFileAtomically((input.parent_path() / "other.csv").string(), "x\n"));
  guardInputs(false);  // off again: the other tests here rewrite what they read
  EXPECT_NO_THROW(writeFileAtomically(input.string(), "a,b\n3,4\n"));
}

// A stop (SIGTERM), in a child process each: the handlers end the process.
namespace {
int debris(const fs::path& beside) {
  int entries = 0;
  for (const auto& e : fs::directory_iterator(beside.parent_path()))
    entries += e.path().filename().string().find(".tmp.") != std::string::npos ? 1 : 0;
  return entries;
}
}  // namespace

TEST(AtomicFileStop, AStopUnwindsAndTheDestructorRemovesTheTemporary) {
  const fs::path path = scratch("unwound.csv");
  EXPECT_EXIT(
      {
        installStopHandlers();
        int signal = 0;
        try {
          AtomicFile file(path.string());
          file.stream() << "half of it";
          std::raise(SIGTERM);
          throwIfStopRequested();
        } catch (const StopRequested& e) {
          signal = e.signal();
        }
        cancelStopBackstop();
        std::exit(signal == SIGTERM && debris(path) == 0 && !fs::exists(path) ? 42 : 1);
      },
      ::testing::ExitedWithCode(42), "");
}

TEST(AtomicFileStop, ASecondSignalRemovesTheTemporaryAtOnce) {
  const fs::path path = scratch("second.csv");
  EXPECT_EXIT(
      {
        installStopHandlers();
        AtomicFile file(path.string());
        file.stream() << "half of it" << std::flush;
        std::raise(SIGTERM);
        std::raise(SIGTERM);  // the backstop: no destructor runs
        std::exit(1);
      },
      ::testing::ExitedWithCode(128 + SIGTERM), "^flexnav: error: stopped by SIGTERM\n$");
  EXPECT_EQ(debris(path), 0);
  EXPECT_FALSE(fs::exists(path));
}

TEST(AtomicFileStop, TheBackstopEndsALoopThatNeverLooks) {
  const fs::path path = scratch("stuck.csv");
  EXPECT_EXIT(
      {
        installStopHandlers();
        AtomicFile file(path.string());
        std::raise(SIGINT);
        for (;;) ::pause();  // until the backstop's alarm, a second later
      },
      ::testing::ExitedWithCode(128 + SIGINT), "^flexnav: error: stopped by SIGINT\n$");
  EXPECT_EQ(debris(path), 0);
}
