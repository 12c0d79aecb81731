// The checks before any expensive work: paths first (the --clusters file,
// --out and --export-clusters before the scene is loaded), a memory
// estimate, and options that conflict.
#include "cluster/methods.hpp"
#include "measure/options_check.hpp"
#include "measure/stages.hpp"
#include "test_support.hpp"

#include <nlohmann/json.hpp>
#include <tbb/task_arena.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;

namespace {

// Small, and with a scene that does not exist: an error about anything else
// shows that it came before the scene was loaded.
RunOptions beforeTheScene(const std::string& name)
{
  RunOptions o;
  o.scene        = (scratch(name) / "no-such-scene.glb").string();
  o.trace.width  = 32;
  o.trace.height = 24;
  o.images       = false;
  o.out          = (scratch(name) / "out").string();
  return o;
}

}  // namespace

TEST(PathsFirst, TheSceneErrorIsTheOnlyOneOfAGoodSetUp)
{
  EXPECT_EQ(runError(beforeTheScene("paths_good")).find("no built-in scene or file named"), 0u);
}

TEST(PathsFirst, ABadClustersFileIsFoundBeforeTheScene)
{
  RunOptions o = beforeTheScene("paths_clu");
  fs::create_directories(scratch("paths_clu"));
  const fs::path clu = scratch("paths_clu") / "bad.clu";
  std::ofstream(clu) << "CLU2 and some bytes";
  o.clusterFiles = {{"file", clu.string()}};
  o.methods.clear();
  EXPECT_EQ(runError(o), clu.string() + ": not a .clu file (no CLU1 header)");
  std::ofstream(clu, std::ios::binary).write("CLU1\1\0\0\0\2\0\0\0", 12);  // 1 cluster, 2 items, no body
  EXPECT_EQ(runError(o), clu.string() + ": the file's size does not match its 1 clusters and 2 items");
}

TEST(PathsFirst, AnUnusableOutIsFoundBeforeTheScene)
{
  RunOptions o = beforeTheScene("paths_out");
  fs::remove_all(scratch("paths_out"));
  fs::create_directories(scratch("paths_out"));
  std::ofstream(scratch("paths_out") / "file") << "x";
  o.out = (scratch("paths_out") / "file").string();
  EXPECT_EQ(runError(o), "--out " + o.out + ": exists and is not a folder");
  o.out = (scratch("paths_out") / "file" / "below").string();  // a parent that is a file
  EXPECT_NE(runError(o).find("cannot create the results folder's parent"), std::string::npos);
}

TEST(PathsFirst, AnUnusableExportFolderIsFoundBeforeTheScene)
{
  RunOptions o = beforeTheScene("paths_export");
  fs::remove_all(scratch("paths_export"));
  fs::create_directories(scratch("paths_export"));
  std::ofstream(scratch("paths_export") / "file") << "x";
  o.exportClusters = (scratch("paths_export") / "file").string();
  EXPECT_EQ(runError(o), "--export-clusters " + o.exportClusters + ": exists and is not a folder");
  o.exportClusters = (scratch("paths_export") / "file" / "clu").string();
  EXPECT_NE(runError(o).find(": cannot create the folder"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(scratch("paths_export") / "file"));
  EXPECT_FALSE(fs::exists(scratch("paths_export") / "out"));  // no results folder either
}

TEST(MemoryEstimate, GrowsWithTrianglesPixelsAndSamples)
{
  RunOptions o;
  o.trace.width = 100, o.trace.height = 10, o.trace.aoSamples = 4, o.views = 2;
  o.images = false;
  EXPECT_EQ(estimatedRunBytes(1000, o),
            1000 * memory::kBytesPerTriangle +
                1000 * (memory::kBytesPerPixel + 2 * memory::kBytesPerPixelView + 8 * memory::kBytesPerAoSample));
  // With images every method (3 by default) keeps its pictures of each view.
  o.images = true;
  EXPECT_EQ(estimatedRunBytes(1000, o),
            1000 * memory::kBytesPerTriangle +
                1000 * (memory::kBytesPerPixel + 2 * memory::kBytesPerPixelView + 8 * memory::kBytesPerAoSample +
                        2 * 3 * memory::kBytesPerPictureCell));
}

TEST(MemoryEstimate, RefusesWhatCannotFitUnlessTold)
{
  RunOptions o;              // 1024x768, 8 AO samples, 1 view
  o.images          = true;  // with the pictures, in every build
  const uint64_t gb = 1'000'000'000;
  EXPECT_NO_THROW(checkMemoryEstimate(1'000'000, o, 4 * gb));
  EXPECT_NO_THROW(checkMemoryEstimate(100'000'000, o, 0));  // memory unknown: no check
  try
  {
    checkMemoryEstimate(100'000'000, o, 4 * gb);
    FAIL() << "expected a refusal";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(),
                 "the run needs about 51.1 GB (100000000 triangles, 1024x768 pixels, 8 AO samples, 3 view(s)), more "
                 "than this machine's 4.0 GB of memory; --ignore-memory-estimate runs it anyway");
  }
  o.ignoreMemoryEstimate = true;
  EXPECT_NO_THROW(checkMemoryEstimate(100'000'000, o, 4 * gb));
}

TEST(MemoryEstimate, AHugeImageIsRefusedByValidateOptions)
{
  RunOptions o;
  o.triangles   = 2000;
  o.trace.width = o.trace.height = limits::kMaxImageSide;
  o.trace.aoSamples              = limits::kMaxAoSamples;  // about 4.6 TB
  EXPECT_THROW(validateOptions(o), std::runtime_error);
  o.ignoreMemoryEstimate = true;
  EXPECT_NO_THROW(validateOptions(o));
}

// --repeat-until and its caps: out of range or a cap below --repeat is
// refused, each in one line naming the option.
TEST(Conflicts, RepeatUntilNeedsSaneCaps)
{
  RunOptions o;
  o.triangles = 2000;
  EXPECT_NO_THROW(validateOptions(o));
  const auto refusal = [&](const RunOptions& bad) {
    try
    {
      validateOptions(bad);
    }
    catch(const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  RunOptions bad  = o;
  bad.repeatUntil = -0.1;
  EXPECT_EQ(refusal(bad), "--repeat-until must be 0 to 1 (got -0.1)");
  bad.repeatUntil = std::nan("");
  EXPECT_NE(refusal(bad).find("--repeat-until must be 0 to 1"), std::string::npos);
  bad             = o;
  bad.repeatUntil = 0.01;
  bad.repeats     = 4;
  bad.maxRepeats  = 2;
  EXPECT_EQ(refusal(bad), "--max-repeats 2 is below --repeat 4: the cap cannot be under the repeats always made");
  bad.maxRepeats    = 4;
  bad.repeatSeconds = -1;
  EXPECT_NE(refusal(bad).find("--repeat-seconds must be 0 to"), std::string::npos);
}

TEST(Conflicts, ADuplicateMethodIsRefused)
{
  RunOptions o = beforeTheScene("dup");
  o.methods    = {"morton", "index", "morton"};
  EXPECT_EQ(runError(o), "--method lists 'morton' twice");
}

TEST(NamedClusters, NamesAreCheckedBeforeTheScene)
{
  RunOptions o = beforeTheScene("method_clusters");
  fs::create_directories(scratch("method_clusters"));
  const fs::path clu = scratch("method_clusters") / "two.clu";
  writeClu(clu.string(), Clustering{"index", {{0, 2}}, {0, 1}});
  const std::string path = clu.string();
  o.clusterFiles         = {{"mine", path}};
  EXPECT_EQ(runError(o).find("no built-in scene or file named"), 0u);  // accepted: the scene is what fails
  o.methodsGiven = true;                                               // beside --method methods too
  EXPECT_EQ(runError(o).find("no built-in scene or file named"), 0u);
  o.clusterFiles = {{"mine", path}, {"mine", path}};
  EXPECT_EQ(runError(o), "--clusters mine=" + path + ": the name 'mine' is given twice");
  o.clusterFiles = {{"clusterlib", path}};
  EXPECT_EQ(runError(o), "--clusters clusterlib=" + path +
                             ": 'clusterlib' is a method's name (clusterlib, index, morton, random, meshopt, flat)");
  for(const std::string& bad : std::vector<std::string>{"", "a b", ".hidden", "x/y", std::string(65, 'n')})
  {
    o.clusterFiles = {{bad, path}};
    EXPECT_NE(runError(o).find(": a name is 1 to 64 letters, digits"), std::string::npos) << "'" << bad << "'";
  }
}

TEST(NamedClusters, TheTextIsNameEqualsFileOrAFile)
{
  EXPECT_EQ(parseNamedClusters("mine=a/b.clu").name, "mine");
  EXPECT_EQ(parseNamedClusters("mine=a/b.clu").path, "a/b.clu");
  EXPECT_EQ(parseNamedClusters("a/b.clu").name, "file");  // what runs recorded before names
  EXPECT_EQ(parseNamedClusters("a/b.clu").path, "a/b.clu");
  EXPECT_EQ(parseNamedClusters("dir/x=1.clu").path, "dir/x=1.clu");  // '/' is no name character
  EXPECT_EQ(parseNamedClusters("v2=dir/x=1.clu").path, "dir/x=1.clu");
  EXPECT_EQ(parseNamedClusters("=x.clu").path, "=x.clu");
}

TEST(Conflicts, TrianglesWithAFileSceneIsWarnedAbout)
{
  RunOptions o;
  o.scene          = "some/scene.glb";
  o.trianglesGiven = true;
  EXPECT_EQ(validateOptions(o).warnings,
            std::vector<std::string>{"--triangles applies to built-in scenes only; some/scene.glb has its own"});
  o.scene = "terrain";  // a built-in: no warning
  EXPECT_TRUE(validateOptions(o).warnings.empty());
}

TEST(Threads, TheRecordHasTheThreadsUsed)
{
  EXPECT_EQ(usedThreads(), tbb::this_task_arena::max_concurrency());
  {
    const ThreadLimit one(1);
    EXPECT_EQ(usedThreads(), 1);
  }
  // --threads 0 is "all": the record gives the count, not the option's 0.
  RunOptions o = beforeTheScene("threads");
  o.scene      = "terrain";
  o.triangles  = 2000;
  o.methods    = {"morton"};
  for(int threads : {0, 1})
  {
    o.trace.threads = threads;
    runClusterlab(o);
    const nlohmann::json run = nlohmann::json::parse(std::ifstream(fs::path(o.out) / "run.json"));
    EXPECT_EQ(run["environment"]["threads"], threads == 0 ? tbb::this_task_arena::max_concurrency() : 1);
  }
}

namespace {

// The numbers of a method's config, by key.
uint64_t configNumber(const std::vector<ConfigValue>& config, const std::string& key)
{
  for(const ConfigValue& c : config)
    if(c.key == key)
      return std::get<uint32_t>(c.value);
  ADD_FAILURE() << "no " << key;
  return 0;
}

}  // namespace

TEST(MethodSizes, MeshoptRecordsTheSizesItWasGiven)
{
  const ClusteringMethod& meshopt = *findMethod("meshopt");
  struct Case
  {
    uint32_t maxSize, maxVertices, recordedSize, recordedVertices;
  };
  for(const Case& c : {Case{128, 0, 128, 255}, Case{130, 64, 128, 64}, Case{1000, 300, 512, 255}, Case{4, 3, 4, 3}})
  {
    ClusterSettings s;
    s.maxSize = c.maxSize, s.maxVertices = c.maxVertices;
    const std::vector<ConfigValue> config = meshopt.config(s);
    EXPECT_EQ(configNumber(config, "max_size"), c.recordedSize) << c.maxSize;
    EXPECT_EQ(configNumber(config, "max_vertices"), c.recordedVertices) << c.maxVertices;
    EXPECT_EQ(cannotHonour(meshopt, s), "");
  }
}

TEST(MethodSizes, WhatAMethodCannotHonourIsRefused)
{
  RunOptions o      = beforeTheScene("meshopt_small");
  o.methods         = {"morton", "meshopt"};
  o.cluster.maxSize = 3, o.cluster.minSize = 1;
  EXPECT_EQ(runError(o), "meshopt cannot honour --max-size 3: its clusters may hold 4 triangles");
  o.methods         = {"clusterlib", "index", "morton", "random", "flat"};  // these honour any size
  o.cluster.maxSize = 1, o.cluster.maxVertices = 3;
  EXPECT_EQ(runError(o).find("no built-in scene or file named"), 0u);
}
