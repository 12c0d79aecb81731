// The bounded reader of outside files (base/outside_file.hpp), the checked
// writer (base/checked_write.hpp) and the grid's bound: each refusal with
// the reason a user can act on, checked on real files of every kind.
#include "base/checked_write.hpp"
#include "base/outside_file.hpp"
#include "sweep/sweep_grid.hpp"
#include "test_scratch.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>

namespace {

namespace fs = std::filesystem;
using namespace clusterlab;

// The message readOutsideFile throws for `path`, or "" when it reads.
std::string refusal(const fs::path& path, uint64_t limit = kMaxRecordFileBytes)
{
  try
  {
    readOutsideFile(path, limit);
    return "";
  }
  catch(const std::runtime_error& e)
  {
    return e.what();
  }
}

TEST(OutsideFile, ReadsARegularFileWhole)
{
  const fs::path file = test::scratch("outside/whole.json");
  std::ofstream(file) << "{\"a\": 1}\n";
  EXPECT_EQ(readOutsideFile(file, 9), "{\"a\": 1}\n");
  EXPECT_EQ(*readOutsideFileIfPresent(file, 9), "{\"a\": 1}\n");
}

TEST(OutsideFile, RefusesWhatIsNoRegularFileBeforeReading)
{
  const fs::path folder = test::scratch("outside/kinds");
  fs::create_directories(folder);
  const fs::path fifo = folder / "fifo", loop = folder / "loop", dangling = folder / "dangling";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);  // read without the check, it would block this test forever
  fs::create_symlink(loop, loop);
  fs::create_symlink(folder / "nothing", dangling);
  const std::pair<fs::path, const char*> cases[] = {
      {fifo, "is a FIFO (named pipe), not a regular file"},
      {"/dev/zero", "is a device, not a regular file"},
      {folder, "is a folder, not a file"},
      {loop, "cannot be read (Too many levels of symbolic links)"},
      {folder / "missing", "no such file"},
      {dangling, "no such file"},
  };
  for(const auto& [path, reason] : cases)
    EXPECT_EQ(refusal(path), path.string() + ": " + reason);
  // Absent is no error for readers that take a missing file as empty; a
  // dangling link is something there, and refused.
  EXPECT_FALSE(readOutsideFileIfPresent(folder / "missing", 10).has_value());
  EXPECT_THROW(readOutsideFileIfPresent(dangling, 10), std::runtime_error);
  EXPECT_THROW(readOutsideFileIfPresent(fifo, 10), std::runtime_error);
}

TEST(OutsideFile, RefusesAFileLargerThanItsLimitBeforeReadingIt)
{
  const fs::path file = test::scratch("outside/large");
  std::ofstream(file) << std::string(2000, 'x');
  EXPECT_EQ(refusal(file, 1999), file.string() +
                                     ": is 2000 bytes, more than the 1999 bytes the harness reads of such a "
                                     "file (it writes far smaller ones)");
  EXPECT_EQ(refusal(file, 2000), "");
  EXPECT_THROW(checkOutsideFile(file, 10), std::runtime_error);
  EXPECT_EQ(checkOutsideFile(file, 2000), 2000u);
}

TEST(CheckedWrite, WritesWholeFilesAndReplacesLinksInsteadOfFollowingThem)
{
  const fs::path folder = test::scratch("written");
  fs::create_directories(folder);
  writeFileChecked(folder / "a.txt", "alpha\n");
  EXPECT_EQ(readOutsideFile(folder / "a.txt", 100), "alpha\n");
  const fs::path victim = folder / "victim.json", link = folder / "compare.json";
  std::ofstream(victim) << "kept";
  fs::create_symlink(victim, link);
  replaceFileChecked(link, "new\n");
  EXPECT_EQ(readOutsideFile(victim, 100), "kept");
  EXPECT_FALSE(fs::is_symlink(link));
  EXPECT_EQ(readOutsideFile(link, 100), "new\n");
  try
  {
    writeFileChecked(folder / "no_such_folder" / "b.txt", "x");
    ADD_FAILURE() << "a file in a missing folder was written";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("b.txt: cannot write (No such file or directory)"), std::string::npos);
  }
}

TEST(GridBound, CountsTheListsBeforeExpandingAndSaturates)
{
  KnobLists l;
  l.scenes    = {"terrain", "city"};
  l.methods   = {"clusterlib", "morton"};
  l.maxSize   = {64, 128, 256};
  l.minSize   = {32};
  l.underfill = {0, 0.1f};
  l.overlap = {0}, l.presplit = {0}, l.maxVertices = {0}, l.underfillVertices = {0};
  l.adjacency = {"none"};
  l.clusters  = {{"mine", "mine.clu", "fnv1a64:0"}};
  EXPECT_EQ(gridPointBound(l), 2u * (2 * 3 * 2 + 1));
  EXPECT_THROW(expandGrid(l, 24), std::runtime_error);
  EXPECT_NO_THROW(expandGrid(l, 26));
  l.underfill.assign(100000, 0.5f);
  l.overlap.assign(100000, 0.5f);
  l.maxSize.assign(100000, 64);
  l.minSize.assign(100000, 32);
  EXPECT_EQ(gridPointBound(l), UINT64_MAX);  // 2 x 2 x 10^20 saturates instead of wrapping
  try
  {
    expandGrid(l);
    ADD_FAILURE() << "a grid of 10^20 points was expanded";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("up to 2^64 points, more than --max-points 100000"), std::string::npos)
        << e.what();
  }
}

}  // namespace
