// The sweep's pure parts: the grid and its shards, points.jsonl and
// points.csv, the rank correlation, the sheet's rows. The sweep itself
// (measuring, shards through GNU parallel, merge, kill and resume) is tested
// by sweep_shards.sh and sweep_resume.sh.
#include "base/rank_correlation.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_sheet.hpp"
#include "sweep/sweep_summary.hpp"
#include "test_scratch.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>

namespace clusterlab {
namespace {

using nlohmann::json;

KnobLists defaultLists()
{
  KnobLists l;
  l.scenes            = {"terrain"};
  l.methods           = {"clusterlib"};
  l.minSize           = {32};
  l.maxSize           = {128};
  l.presplit          = {0};
  l.maxVertices       = {0};
  l.underfill         = {0.1f};
  l.overlap           = {0.1f};
  l.underfillVertices = {0.0f};
  l.adjacency         = {"none"};
  return l;
}

TEST(SweepGrid, CrossProductOfTheListsInOrder)
{
  KnobLists l                        = defaultLists();
  l.underfill                        = {0.0f, 0.5f, 1.0f};
  l.overlap                          = {0.0f, 1.0f};
  const std::vector<SweepPoint> grid = expandGrid(l);
  ASSERT_EQ(grid.size(), 6u);
  for(size_t k = 0; k < grid.size(); ++k)
  {
    EXPECT_EQ(grid[k].index, k);
    EXPECT_EQ(grid[k].settings.underfill, l.underfill[k / 2]);  // overlap varies fastest
    EXPECT_EQ(grid[k].settings.overlap, l.overlap[k % 2]);
  }
}

TEST(SweepGrid, KnobsAMethodIgnoresDoNotMultiplyItsPoints)
{
  KnobLists l = defaultLists();
  l.methods   = {"clusterlib", "morton", "meshopt", "flat"};
  l.underfill = {0.0f, 1.0f};
  l.overlap   = {0.0f, 1.0f};
  l.maxSize   = {64, 128, 130};  // meshopt rounds 130 down to 128
  std::map<std::string, size_t> perMethod;
  for(const SweepPoint& p : expandGrid(l))
    ++perMethod[p.method->name];
  EXPECT_EQ(perMethod["clusterlib"], 12u);
  EXPECT_EQ(perMethod["morton"], 3u);
  EXPECT_EQ(perMethod["meshopt"], 2u);
  EXPECT_EQ(perMethod["flat"], 1u);
}

TEST(SweepGrid, ShardsPartitionTheGrid)
{
  KnobLists l                        = defaultLists();
  l.scenes                           = {"terrain", "city"};
  l.underfill                        = {0.0f, 0.25f, 0.5f, 1.0f};
  l.overlap                          = {0.0f, 1.0f};
  const std::vector<SweepPoint> grid = expandGrid(l);
  for(size_t n : {1u, 3u, 7u, 16u, 40u})
  {
    std::multiset<size_t> union_;
    for(size_t i = 0; i < n; ++i)
      for(const SweepPoint& p : grid)
        if(Shard{i, n}.holds(p.index))
          union_.insert(p.index);
    EXPECT_EQ(union_.size(), grid.size()) << n << " shards";
    EXPECT_EQ(std::set<size_t>(union_.begin(), union_.end()).size(), grid.size()) << n << " shards";
  }
}

TEST(SweepGrid, ParsesShardsAndRefusesBadOnes)
{
  const Shard s = parseShard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  for(const char* bad : {"5/5", "1/0", "1", "a/2", "-1/2", "1/2/3", ""})
    EXPECT_THROW(parseShard(bad), std::runtime_error) << bad;
}

TEST(SweepGrid, GridJsonRoundTrips)
{
  KnobLists l = defaultLists();
  l.underfill = {0.0f, 0.1f, 0.25f};
  l.adjacency = {"none", "edges"};
  const RunOptions o;
  const KnobLists  back = listsFromGridJson(gridJson(l, o));
  EXPECT_EQ(back.underfill, l.underfill);
  EXPECT_EQ(back.adjacency, l.adjacency);
  EXPECT_EQ(gridJson(back, o), gridJson(l, o));
}

TEST(SweepGrid, RefusesAnInvalidPointBeforeAnyWork)
{
  KnobLists l = defaultLists();
  l.minSize   = {16, 64};
  l.maxSize   = {32, 128};
  RunOptions base;
  base.triangles = 2000;
  try
  {
    validateGrid(expandGrid(l), base);
    FAIL() << "min-size 64 with max-size 32 was accepted";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("grid point 1 "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--min-size must not exceed --max-size"), std::string::npos) << e.what();
  }
}

TEST(SweepGrid, RecordKeyMatchesThePointKey)
{
  const SweepPoint p = expandGrid(defaultLists())[0];
  json             record{{"scene", "terrain"}, {"method", "clusterlib"}};
  record["config"] = json::parse(p.key.substr(p.key.find('{')));
  EXPECT_EQ(recordKey(record), p.key);
  EXPECT_THROW(recordKey(json{{"scene", "terrain"}}), std::runtime_error);
}

// 1..5 against 5, 6, 7, 8, 7: y's ranks are 1, 2, 3.5, 5, 3.5 (the two 7s
// share 3 and 4); about the mean rank 3, x's are -2..2 and y's -2, -1, 0.5,
// 2, 0.5; sum of products 8, sums of squares 10 and 9.5: rho = 8 / sqrt(95).
TEST(RankCorrelation, HandWorkedWithTies)
{
  EXPECT_EQ(ranks({10, 20, 20, 30}), (std::vector<double>{1, 2.5, 2.5, 4}));
  const std::optional<double> rho = spearman({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7});
  ASSERT_TRUE(rho);
  EXPECT_NEAR(*rho, 8.0 / std::sqrt(95.0), 1e-12);
  EXPECT_NEAR(*spearman({1, 2, 3}, {30, 20, 10}), -1.0, 1e-12);
  EXPECT_NEAR(*spearman({1, 2, 3, 4}, {1, 4, 9, 16}), 1.0, 1e-12);  // any increasing map
  EXPECT_FALSE(spearman({1, 2}, {1, 2}));                           // too few
  EXPECT_FALSE(spearman({1, 2, 3}, {4, 4, 4}));                     // no order
}

json record(const std::string& scene, float underfill, float overlap, double metric, double primaryTwoLevel)
{
  return {{"scene", scene},
          {"method", "clusterlib"},
          {"schema_version", 1},
          {"config", {{"cost_underfill", underfill}, {"cost_overlap", overlap}, {"max_size", 128}}},
          {"cluster_count", 10},
          {"sa_ratio", metric},
          {"visits_per_ao_ray", metric},
          {"primary_mrays_flat", 10.0},
          {"primary_mrays_two_level", primaryTwoLevel},
          {"ao_mrays_flat", 0.0},
          {"ao_mrays_two_level", 0.0}};
}

TEST(SweepSummary, CorrelatesEachMetricWithTheTimeRatio)
{
  // Time ratio = 10 / two-level Mrays: 1, 2, 4 and 5 for sa_ratio 1, 2, 3, 4.
  const std::vector<json> records{record("a", 0, 0, 1, 10), record("a", 0, 1, 2, 5), record("a", 1, 0, 3, 2.5),
                                  record("a", 1, 1, 4, 2), record("b", 0, 0, 1, 1)};
  const json              summary = correlationSummary(records);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0]["points"], 4);
  EXPECT_NEAR(summary[0]["metrics"]["sa_ratio"]["primary_time_ratio"].get<double>(), 1.0, 1e-12);
  EXPECT_TRUE(summary[0]["metrics"]["sa_ratio"]["ao_time_ratio"].is_null());            // no AO rays
  EXPECT_TRUE(summary[0]["metrics"]["overlap_ratio"]["primary_time_ratio"].is_null());  // absent
  EXPECT_TRUE(summary[1]["metrics"]["sa_ratio"]["primary_time_ratio"].is_null());       // one point
}

TEST(SweepSheet, CornersAndTheBestPoint)
{
  // A 3x3 grid whose metric is lowest at its centre (0.5, 0.5).
  std::vector<json> records;
  for(float u : {0.0f, 0.5f, 1.0f})
    for(float o : {0.0f, 0.5f, 1.0f})
      records.push_back(record("a", u, o, std::abs(u - 0.5) + std::abs(o - 0.5), 1));
  const SheetSelection s = selectSheetRows(records, "visits_per_ao_ray");
  EXPECT_EQ(s.rows, (std::vector<size_t>{0, 2, 6, 8, 4}));
  EXPECT_EQ(s.best, 4u);
  EXPECT_EQ(s.corners, 4u);
  EXPECT_EQ(varyingKnobs(records), (std::vector<std::string>{"cost_overlap", "cost_underfill"}));
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

TEST(SweepPoints, ResumeDropsATruncatedLastLineMergeRefusesIt)
{
  const std::string path  = test::scratch("points_truncated.jsonl").string();
  const std::string whole = record("a", 0, 0, 1, 1).dump() + "\n" + record("a", 0, 1, 1, 1).dump() + "\n";
  writeText(path, whole + "{\"scene\": \"a\", \"meth");
  const PointLines lines = readPointLines(path, LastLine::dropIfTruncated);
  EXPECT_EQ(lines.records.size(), 2u);
  EXPECT_TRUE(lines.droppedLast);
  EXPECT_EQ(lines.wholeBytes, whole.size());
  EXPECT_THROW(readPointLines(path, LastLine::mustBeWhole), std::runtime_error);

  PointWriter(path, lines.wholeBytes).append(record("a", 1, 0, 1, 1).dump());
  EXPECT_EQ(readPointLines(path, LastLine::mustBeWhole).records.size(), 3u);
}

TEST(SweepPoints, RefusesADamagedRecordAnywhereButLast)
{
  const std::string path = test::scratch("points_damaged.jsonl").string();
  writeText(path, record("a", 0, 0, 1, 1).dump() + "\n{\"scene\": \"a\"}\n" + record("a", 0, 1, 1, 1).dump() + "\n");
  try
  {
    readPointLines(path, LastLine::dropIfTruncated);
    FAIL() << "a record without method was accepted";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("points_damaged.jsonl:2: a damaged record"), std::string::npos) << e.what();
  }
}

TEST(SweepPoints, CsvFlattensNestedFieldsAndQuotes)
{
  const std::vector<json> records{
      {{"scene", "a"}, {"method", "m"}, {"config", {{"k", 1}}}, {"h", {1, 2}}, {"note", "x,y"}, {"n", nullptr}},
      {{"scene", "b"}, {"method", "m"}, {"config", {{"k", 2}}}, {"extra", 3.5}}};
  EXPECT_EQ(pointsCsv(records), "scene,method,config.k,h,n,note,extra\n"
                                "a,m,1,1;2,,\"x,y\",\n"
                                "b,m,2,,,,3.5\n");
}

}  // namespace
}  // namespace clusterlab
