// The results folder is complete or absent (results_folder.hpp), a run
// stops at the next safe point after a signal (interrupt.hpp), and an
// exported .clu is never half-written.
#include "base/interrupt.hpp"
#include "base/metric_catalogue.hpp"
#include "base/results_folder.hpp"
#include "cluster/methods.hpp"
#include "measure/stages.hpp"
#include "report/run_report.hpp"
#include "test_scratch.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <stdexcept>

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;

namespace {

void writeText(const fs::path& path, const std::string& text)
{
  std::ofstream(path) << text;
}

// The names in `folder`, sorted.
std::vector<std::string> namesIn(const fs::path& folder)
{
  std::vector<std::string> names;
  for(const fs::directory_entry& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string errorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch(const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}

// Runs the test in a fresh folder as working directory (the default results
// folder is relative to it).
struct InFolder
{
  fs::path before = fs::current_path();
  explicit InFolder(const fs::path& folder)
  {
    fs::remove_all(folder);
    fs::create_directories(folder);
    fs::current_path(folder);
  }
  ~InFolder() { fs::current_path(before); }
};

}  // namespace

TEST(ResultsFolder, WritesBesideTheDestinationAndRenamesAtCommit)
{
  const fs::path parent = scratch("rf_commit");
  fs::remove_all(parent);
  const fs::path out = parent / "out";
  ResultsFolder  folder(out.string(), "terrain");
  EXPECT_EQ(folder.temporary().parent_path(), parent);
  EXPECT_TRUE(fs::is_directory(folder.temporary()));
  EXPECT_FALSE(fs::exists(out));
  writeText(folder.temporary() / "run.json", R"({"tool": "clusterlab"})");
  EXPECT_EQ(folder.commit(), out);
  EXPECT_EQ(namesIn(parent), std::vector<std::string>{"out"});
  EXPECT_EQ(namesIn(out), std::vector<std::string>{"run.json"});
}

TEST(ResultsFolder, AnExportFolderInsideGoesIntoTheTemporaryFolder)
{
  const fs::path parent = scratch("rf_inside");
  fs::remove_all(parent);
  const ResultsFolder folder((parent / "out").string(), "terrain");
  EXPECT_EQ(folder.inside((parent / "out" / "clu").string()), (folder.temporary() / "clu").string());
  EXPECT_EQ(folder.inside((parent / "out" / "a" / ".." / "clu").string()), (folder.temporary() / "clu").string());
  EXPECT_EQ(folder.inside((parent / "elsewhere").string()), (parent / "elsewhere").string());
  EXPECT_EQ(folder.inside((parent / "out2").string()), (parent / "out2").string());
  EXPECT_EQ(folder.inside(""), "");
}

TEST(ResultsFolder, AFailedRunLeavesNothing)
{
  const fs::path parent = scratch("rf_failed");
  fs::remove_all(parent);
  {
    ResultsFolder folder((parent / "out").string(), "terrain");
    writeText(folder.temporary() / "ao.png", "half an image");
  }
  EXPECT_TRUE(namesIn(parent).empty());
}

TEST(ResultsFolder, APreviousResultsFolderIsReplacedWhole)
{
  const fs::path parent = scratch("rf_replace");
  fs::remove_all(parent);
  const fs::path out = parent / "out";
  fs::create_directories(out);
  writeText(out / "run.json", R"({"tool": "clusterlab", "old": true})");
  writeText(out / "morton_visits.png", "an image of the old run");
  ResultsFolder folder(out.string(), "terrain");
  writeText(folder.temporary() / "run.json", R"({"tool": "clusterlab"})");
  folder.commit();
  EXPECT_EQ(namesIn(parent), std::vector<std::string>{"out"});  // no old copy left aside
  EXPECT_EQ(namesIn(out), std::vector<std::string>{"run.json"});
}

TEST(ResultsFolder, AnEmptyFolderIsTaken)
{
  const fs::path out = scratch("rf_empty") / "out";
  fs::remove_all(out.parent_path());
  fs::create_directories(out);
  ResultsFolder folder(out.string(), "terrain");
  writeText(folder.temporary() / "run.json", R"({"tool": "clusterlab"})");
  EXPECT_EQ(folder.commit(), out);
  EXPECT_TRUE(fs::exists(out / "run.json"));
}

TEST(ResultsFolder, OtherFoldersAndFilesAreRefused)
{
  const fs::path parent = scratch("rf_refuse");
  fs::remove_all(parent);
  fs::create_directories(parent / "photos");
  writeText(parent / "photos" / "holiday.jpg", "not results");
  fs::create_directories(parent / "other_tool");
  writeText(parent / "other_tool" / "run.json", R"({"tool": "something else"})");
  writeText(parent / "a_file", "text");
  for(const char* name : {"photos", "other_tool"})
    EXPECT_NE(errorOf([&] {
                ResultsFolder((parent / name).string(), "terrain");
              }).find("neither empty nor a clusterlab results folder"),
              std::string::npos)
        << name;
  EXPECT_NE(errorOf([&] { ResultsFolder((parent / "a_file").string(), "terrain"); }).find("is not a folder"),
            std::string::npos);
  EXPECT_EQ(namesIn(parent / "photos"), std::vector<std::string>{"holiday.jpg"});
  EXPECT_EQ(namesIn(parent), (std::vector<std::string>{"a_file", "other_tool", "photos"}));
}

TEST(ResultsFolder, DefaultNamesNeverCollide)
{
  const InFolder here(scratch("rf_default"));
  // Two folders made in the same second, committed in turn: two names. (A
  // second boundary between the two makes distinct names anyway: try again.)
  for(int attempt = 0; attempt < 3; ++attempt)
  {
    fs::remove_all("results");
    ResultsFolder  first("", "terrain"), second("", "terrain");
    const fs::path a = first.commit(), b = second.commit();
    if(b.string().rfind(a.string(), 0) != 0)
      continue;
    EXPECT_EQ(b.string(), a.string() + "-2");
    EXPECT_EQ(namesIn("results/runs").size(), 2u);
    return;
  }
  FAIL() << "three second boundaries in a row";
}

TEST(Interrupt, ARaisedFlagStopsAtTheNextSafePoint)
{
  const InterruptGuard guard;
  EXPECT_NO_THROW(checkInterrupt());
  raiseInterruptFlag(SIGINT);
  try
  {
    checkInterrupt();
    FAIL() << "expected Interrupted";
  }
  catch(const Interrupted& e)
  {
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_STREQ(e.what(), "interrupted by SIGINT; no results written");
  }
}

TEST(Interrupt, TheHandlerRecordsTheSignal)
{
  const InterruptGuard guard;
  std::raise(SIGTERM);  // caught: the process goes on
  EXPECT_THROW(checkInterrupt(), Interrupted);
}

TEST(ExportClusters, AFailedWriteLeavesNoFile)
{
  const fs::path folder = scratch("clu_write");
  fs::remove_all(folder);
  fs::create_directories(folder);
  Clustering c{"index", {{0, 2}}, {0, 1}};
  writeClu((folder / "index.clu").string(), c);
  EXPECT_EQ(namesIn(folder), std::vector<std::string>{"index.clu"});  // no temporary file left
  EXPECT_EQ(readClu((folder / "index.clu").string(), 2).items, c.items);
  fs::create_directories(folder / "taken.clu" / "inside");  // a folder where the file should go
  EXPECT_THROW(writeClu((folder / "taken.clu").string(), c), std::runtime_error);
  EXPECT_EQ(namesIn(folder), (std::vector<std::string>{"index.clu", "taken.clu"}));
}

// The metric catalogue and run.json agree: every number a method entry
// records is a catalogued metric and every catalogued metric is recorded,
// so a new figure cannot reach run.json without its label, direction and
// role, nor a catalogue entry name a field that does not exist.
TEST(MetricCatalogue, NamesExactlyTheFiguresOfAMethodEntry)
{
  MethodResult result;
  result.method                = "clusterlib";
  result.clusters              = ClusterFigures{};
  const nlohmann::json  record = methodRecordJson(result, FlatFigures{});
  std::set<std::string> recorded, catalogued;
  for(auto it = record.begin(); it != record.end(); ++it)
  {
    if(it.key() == "build")
      for(auto b = it->begin(); b != it->end(); ++b)
        recorded.insert("build." + b.key());
    else if(it->is_number())
      recorded.insert(it.key());
  }
  for(const MetricInfo& m : metricCatalogue())
  {
    EXPECT_TRUE(catalogued.insert(m.name).second) << m.name << " twice";
    EXPECT_FALSE(m.gated && !m.compared) << m.name;
    EXPECT_FALSE(m.objective && m.measured == Measured::timing) << m.name << ": a tune must not chase noise";
    EXPECT_FALSE(m.gated && m.measured != Measured::exact) << m.name << ": only exact figures gate";
  }
  EXPECT_EQ(recorded, catalogued);
  // metrics.json holds the same names.
  const nlohmann::json json = nlohmann::json::parse(metricCatalogueJson());
  ASSERT_EQ(json["metrics"].size(), catalogued.size());
  for(const nlohmann::json& m : json["metrics"])
    EXPECT_TRUE(catalogued.count(m["name"].get<std::string>())) << m["name"];
}
