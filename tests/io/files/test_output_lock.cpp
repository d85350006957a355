#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "io/files/output_lock.h"

using namespace flexnav;
namespace fs = std::filesystem;

TEST(OutputLock, ASecondWriterOfOneOutputIsRefusedUntilTheFirstEnds) {
  const fs::path dir = fs::temp_directory_path() / ("flexnav_lock_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "run.fnrec").string();
  {
    const OutputLock first(out);
    EXPECT_TRUE(fs::exists(out + ".lock"));
    try {
      const OutputLock second(out);
      FAIL() << "a second lock on " << out;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), out + ": another run is writing it (" + out + ".lock)");
    }
    EXPECT_NO_THROW(OutputLock((dir / "other.fnrec").string()));  // another output: its own lock
  }
  EXPECT_FALSE(fs::exists(out + ".lock"));
  EXPECT_NO_THROW(OutputLock{out});
  fs::remove_all(dir);
}
