// The sweep's pure parts: the grid and its shards, points.jsonl and
// points.csv, the rank correlation, the sheet's rows. The sweep itself
// (measuring, shards through GNU parallel, merge, kill and resume) is tested
// by sweep_shards.sh and sweep_resume.sh.
#include "base/json_csv.hpp"
#include "base/least_squares.hpp"
#include "base/rank_correlation.hpp"
#include "base/spread.hpp"
#include "records/sweep_points.hpp"
#include "sweep/calibrate.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_sheet.hpp"
#include "sweep/sweep_summary.hpp"
#include "test_scratch.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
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

TEST(RankCorrelation, PermutationPIsExactUpToEightPoints)
{
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8};
  // rho 1: only the same and the reversed of the 8! = 40320 orderings reach |rho| = 1.
  EXPECT_DOUBLE_EQ(*spearmanPermutationP(x, x), 2.0 / 40320.0);
  // Two neighbours swapped: sum d^2 = 2, rho = 1 - 6 * 2 / (8 * 63) = 0.97619. As
  // far from 0 are the identity and the 7 single neighbour swaps, and their 8
  // reversals: p = 16 / 40320.
  const std::vector<double> swapped{1, 2, 3, 4, 5, 6, 8, 7};
  EXPECT_NEAR(*spearman(x, swapped), 1.0 - 12.0 / 504.0, 1e-12);
  EXPECT_DOUBLE_EQ(*spearmanPermutationP(x, swapped), 16.0 / 40320.0);
  // rho 0 (sum d^2 = n (n^2 - 1) / 6 = 84): every ordering is as far from 0.
  const std::vector<double> none{1, 4, 6, 7, 8, 5, 3, 2};
  ASSERT_NEAR(*spearman(x, none), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(*spearmanPermutationP(x, none), 1.0);
  // Ten points: 20,000 seeded shuffles and the observed ordering; a perfect
  // order is met by chance with probability 2 / 10!, so p is 1 / 20001.
  const std::vector<double> ten{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_DOUBLE_EQ(*spearmanPermutationP(ten, ten), 1.0 / 20001.0);
  EXPECT_FALSE(spearmanPermutationP({1, 2, 3}, {4, 4, 4}));
  // Noise ceilings by Spearman-Brown: sqrt(2r / (1 + r)).
  EXPECT_DOUBLE_EQ(noiseCeiling(1.0), 1.0);
  EXPECT_DOUBLE_EQ(noiseCeiling(0.5), std::sqrt(2.0 / 3.0));
  EXPECT_DOUBLE_EQ(noiseCeiling(-0.2), 0.0);
}

// A clusterlib point whose primary throughput ratio repeats as `samples`
// (the median is the reported ratio), its metric `metric`.
json repeatedPoint(const std::string& method, double metric, const std::vector<double>& samples,
                   const std::string& environment = "")
{
  json r{{"scene", "a"},
         {"method", method},
         {"cluster_count", 10},
         {"sa_ratio", metric},
         {"config", json::object()},
         {"primary_ratio", spreadOf(samples).median},
         {"ao_ratio", nullptr},
         {"spread", {{"primary_ratio", {{"samples", samples}}}}}};
  if(!environment.empty())
    r["environment_key"] = environment;
  return r;
}

TEST(SweepSummary, CorrelatesPerMethodWithPAndTheNoiseCeiling)
{
  // Eight clusterlib points: the time ratio (1 / throughput ratio) rises with
  // sa_ratio, and both halves of the repeats order the points alike.
  std::vector<json> records;
  for(int k = 0; k < 8; ++k)
  {
    const double ratio = 1.0 / (1.0 + k);  // time ratio 1 + k
    records.push_back(repeatedPoint("clusterlib", k, {ratio, ratio * 1.01, ratio * 0.99, ratio}));
  }
  records.push_back(repeatedPoint("morton", 3.0, {0.5, 0.5}));  // a baseline: one point, apart
  const json summary = correlationSummary(records);
  ASSERT_EQ(summary.size(), 2u);
  const json& c = summary[0];
  EXPECT_EQ(c["method"], "clusterlib");
  EXPECT_EQ(c["points"], 8);
  const json& sa = c["metrics"]["sa_ratio"]["primary_time_ratio"];
  EXPECT_DOUBLE_EQ(sa["rho"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(sa["p"].get<double>(), 2.0 / 40320.0);
  EXPECT_EQ(sa["n"], 8);
  EXPECT_TRUE(c["metrics"]["sa_ratio"]["ao_time_ratio"].is_null());            // no AO ratio
  EXPECT_TRUE(c["metrics"]["overlap_ratio"]["primary_time_ratio"].is_null());  // absent
  EXPECT_DOUBLE_EQ(c["noise"]["primary_time_ratio"]["split_half_rho"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(c["noise"]["primary_time_ratio"]["ceiling"].get<double>(), 1.0);
  // The baseline's one point: no table, and the reason.
  EXPECT_EQ(summary[1]["method"], "morton");
  EXPECT_FALSE(summary[1].contains("metrics"));
  EXPECT_NE(correlationTable(summary).find("fewer than 8 points"), std::string::npos);

  // Seven points are too few, however clear the order.
  records.resize(7);
  EXPECT_TRUE(correlationSummary(records)[0].contains("note"));
}

// The table does not over-claim: a rho above the noise ceiling is marked,
// rows are sorted by AO rho, metrics that rank alike share a row, and each
// ray kind gets a verdict from the credible rows only.
TEST(SweepSummary, TheTableMarksWhatIsAboveTheCeiling)
{
  const auto rho = [](double r, double p) { return json{{"rho", r}, {"p", p}, {"n", 16}}; };
  json       g{{"scene", "s"}, {"method", "clusterlib"}, {"points", 16}};
  g["noise"]   = {{"primary_time_ratio", nullptr},
                  {"ao_time_ratio", {{"split_half_rho", 0.33}, {"ceiling", 0.5}, {"n", 16}}}};
  g["metrics"] = {
      {"m_above", {{"primary_time_ratio", nullptr}, {"ao_time_ratio", rho(0.9, 0.001)}}},
      {"m_low", {{"primary_time_ratio", nullptr}, {"ao_time_ratio", rho(-0.2, 0.4)}}},
      {"m_twin_a", {{"primary_time_ratio", nullptr}, {"ao_time_ratio", rho(0.4, 0.01)}}},
      {"m_twin_b", {{"primary_time_ratio", nullptr}, {"ao_time_ratio", rho(0.4, 0.01)}}},
      {"m_unsure", {{"primary_time_ratio", nullptr}, {"ao_time_ratio", rho(0.45, 0.2)}}},
  };
  const std::string table = correlationTable(json::array({g}));
  const size_t above = table.find("m_above"), unsure = table.find("m_unsure"), twins = table.find("m_twin_a, m_twin_b"),
               low = table.find("m_low");
  ASSERT_NE(twins, std::string::npos) << table;  // one row for the two
  EXPECT_EQ(table.find("m_twin_b", twins + std::string("m_twin_a, m_twin_b").size()), std::string::npos) << table;
  EXPECT_LT(above, unsure);
  EXPECT_LT(unsure, twins);
  EXPECT_LT(twins, low);
  // Only the row above the ceiling carries the mark.
  const std::string aboveRow = table.substr(above, table.find('\n', above) - above);
  EXPECT_NE(aboveRow.find("!"), std::string::npos) << aboveRow;
  EXPECT_EQ(table.substr(twins, table.find('\n', twins) - twins).find("!"), std::string::npos) << table;
  EXPECT_NE(table.find("!: above the noise ceiling, not credible"), std::string::npos) << table;
  // The verdict: not m_above (above the ceiling) nor m_unsure (p 0.2).
  EXPECT_NE(table.find("AO: m_twin_a follows the clock best (+0.400, ceiling 0.500)"), std::string::npos) << table;
  EXPECT_NE(table.find("primary: no verdict"), std::string::npos) << table;
  // With only the impossible row, no metric follows the clock credibly.
  g["metrics"].erase("m_twin_a"), g["metrics"].erase("m_twin_b");
  EXPECT_NE(correlationTable(json::array({g})).find("AO: no metric follows the clock credibly (ceiling 0.500)"),
            std::string::npos);
}

TEST(SweepSummary, ShardsOfDifferentEnvironmentsAreCorrelatedApart)
{
  std::vector<json> records;
  for(int k = 0; k < 16; ++k)
    records.push_back(repeatedPoint("clusterlib", k, {1.0 / (1.0 + k)}, k < 8 ? "cpu A avx2" : "cpu B sse4.2"));
  const json summary = correlationSummary(records);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0]["environment"], "cpu A avx2");
  EXPECT_EQ(summary[1]["environment"], "cpu B sse4.2");
  EXPECT_EQ(summary[0]["points"], 8);
  // One repeat each: no split half, so the ceiling is unknown and says why.
  EXPECT_TRUE(summary[0]["noise"]["primary_time_ratio"].is_null());
  EXPECT_NE(correlationTable(summary).find("needs --repeat 2"), std::string::npos);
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
  EXPECT_EQ(recordsCsv(records), "scene,method,config.k,h,n,note,extra\n"
                                 "a,m,1,1;2,,\"x,y\",\n"
                                 "b,m,2,,,,3.5\n");
}

// Non-negative least squares (base/least_squares.hpp) on data with known
// answers.
TEST(LeastSquares, NonNegativeFitsKnownAnswers)
{
  // y = 2 * a + 3 * b exactly: both free, recovered.
  const Matrix              a = {{1, 0}, {0, 1}, {1, 1}, {2, 1}};
  const std::vector<double> y = {2, 3, 5, 7};
  NonNegativeFit            f = nonNegativeLeastSquares(a, y);
  ASSERT_TRUE(f.solved);
  EXPECT_NEAR(f.x[0], 2.0, 1e-9);
  EXPECT_NEAR(f.x[1], 3.0, 1e-9);
  EXPECT_FALSE(f.atZero[0] || f.atZero[1]);
  EXPECT_NEAR(f.residual, 0.0, 1e-12);

  // y falls with the second column: unconstrained, y = 5 - 1 * c, a negative
  // weight. Held at zero, the first takes the mean of y, 2.5.
  const Matrix              falling = {{1, 1}, {1, 2}, {1, 3}, {1, 4}};
  const std::vector<double> down    = {4, 3, 2, 1};
  std::vector<double>       unconstrained;
  ASSERT_TRUE(solveLinear({{4, 10}, {10, 30}}, {10, 20}, unconstrained));  // its normal equations
  EXPECT_NEAR(unconstrained[0], 5.0, 1e-9);
  EXPECT_NEAR(unconstrained[1], -1.0, 1e-9);
  f = nonNegativeLeastSquares(falling, down);
  ASSERT_TRUE(f.solved);
  EXPECT_NEAR(f.x[0], 2.5, 1e-9);
  EXPECT_EQ(f.x[1], 0.0);
  EXPECT_TRUE(f.atZero[1]);
  EXPECT_FALSE(f.atZero[0]);
  EXPECT_NEAR(f.residual, 2.25 + 0.25 + 0.25 + 2.25, 1e-9);
  EXPECT_EQ(f.errors[1], 0.0);
  EXPECT_GT(f.errors[0], 0.0);

  // A column of zeros and all-negative targets: nothing can be fitted, so
  // all stay at zero (and the solve does not loop).
  f = nonNegativeLeastSquares({{0, 1}, {0, 2}}, {-1, -2});
  ASSERT_TRUE(f.solved);
  EXPECT_EQ(f.x, (std::vector<double>{0, 0}));
  EXPECT_TRUE(f.atZero[0] && f.atZero[1]);
  // Two equal columns: the first freed takes it all, the second is not freed
  // (its gradient is then zero); no division by a singular system.
  f = nonNegativeLeastSquares({{1, 1}, {2, 2}}, {2, 4});
  ASSERT_TRUE(f.solved);
  EXPECT_NEAR(f.x[0] + f.x[1], 2.0, 1e-9);
}

// Synthetic points of `base.size()` scenes: ns per ray = base[scene] + 2 * nodes
// + 30 * instances + 10 * triangles (triangle = `triangle` when given),
// with counts that vary apart.
std::vector<CalibrationPoint> syntheticPoints(const std::vector<double>& base, double triangle = 10.0)
{
  std::vector<CalibrationPoint> points;
  for(size_t scene = 0; scene < base.size(); ++scene)
    for(int k = 0; k < 8; ++k)
    {
      CalibrationPoint p;
      p.scene              = scene;
      p.flat.nodes         = 20.0 + double(scene) * 5;
      p.flat.triangles     = 4.0 + double(scene);
      p.twoLevel.topNodes  = 1.0 + k % 3;
      p.twoLevel.nodes     = 4.0 + (k * 7) % 5 + double(scene);
      p.twoLevel.instances = 0.5 + (k * 3) % 4;
      p.twoLevel.triangles = 2.0 + (k * k) % 6;
      for(TimedStructure* s : {&p.flat, &p.twoLevel})
        s->secondsPerRay =
            1e-9 * (base[scene] + 2 * (s->topNodes + s->nodes) + 30 * s->instances + triangle * s->triangles);
      points.push_back(p);
    }
  return points;
}

// The calibration (sweep/calibrate.hpp) recovers the model it was given,
// never fits a negative weight, and checks itself on scenes left out.
TEST(Calibrate, RecoversKnownWeightsWithoutNegativeOnes)
{
  // One base of 50 ns in every scene: the ratios are exactly the model's.
  const std::vector<CalibrationPoint> points = syntheticPoints({50.0, 50.0, 50.0});
  const CostFit                       fit    = fitCostModel(points);
  ASSERT_TRUE(fit.solved);
  EXPECT_EQ(fit.points, 24u);
  EXPECT_NEAR(fit.weights.ray, 50.0, 1e-6);
  EXPECT_NEAR(fit.weights.node, 2.0, 1e-6);
  EXPECT_NEAR(fit.weights.instance, 30.0, 1e-6);
  EXPECT_NEAR(fit.weights.triangle, 10.0, 1e-6);
  EXPECT_NEAR(fit.rSquared, 1.0, 1e-9);
  EXPECT_FALSE(fit.nodeHeld || fit.instanceHeld || fit.triangleHeld);
  for(const CalibrationPoint& p : points)
    EXPECT_NEAR(predictedRatio(p, fit.weights), measuredRatio(p), 1e-9);
  // With different bases per scene (50, 80, 60) no one base is exact, but
  // the fit still explains most of the ratios.
  const CostFit rough = fitCostModel(syntheticPoints({50.0, 80.0, 60.0}));
  ASSERT_TRUE(rough.solved);
  EXPECT_LT(rough.rSquared, 1.0);
  EXPECT_GT(rough.rSquared, 0.5);

  // Triangles that make a ray faster (-3 ns each): the unconstrained fit
  // would say so; this one holds a weight at zero, and none is negative.
  const CostFit held = fitCostModel(syntheticPoints({50.0, 50.0, 50.0}, -3.0));
  ASSERT_TRUE(held.solved);
  EXPECT_TRUE(held.nodeHeld || held.instanceHeld || held.triangleHeld);
  EXPECT_GE(held.weights.ray, 0.0);
  EXPECT_GE(held.weights.node, 0.0);
  EXPECT_GE(held.weights.instance, 0.0);
  EXPECT_GE(held.weights.triangle, 0.0);
  EXPECT_LT(held.rSquared, 1.0);

  // Three points are too few for three weights and a residual.
  EXPECT_FALSE(fitCostModel({points.begin(), points.begin() + 3}).solved);
  EXPECT_TRUE(fitCostModel({points.begin(), points.begin() + 4}).solved);
}

TEST(Calibrate, LeavesOneSceneOut)
{
  // Three scenes of one base: left out, each is predicted exactly from the
  // other two. A fourth scene of a far larger base is not: its left-out
  // error is the largest, and the fixed wrong weights' error is above zero.
  const CostWeights       fixed{0.0, 1.0, 30.0, 10.0};
  std::vector<SceneCheck> c = checkScenes(syntheticPoints({60.0, 60.0, 60.0}), 3, fixed);
  ASSERT_EQ(c.size(), 3u);
  for(const SceneCheck& s : c)
  {
    EXPECT_EQ(s.points, 8u);
    EXPECT_NEAR(s.leftOutError, 0.0, 1e-9);
    EXPECT_NEAR(s.fittedError, 0.0, 1e-9);
    EXPECT_GT(s.fixedError, 0.01);  // no base, node 1: every ratio too far from 1
    EXPECT_TRUE(std::isfinite(s.fixedRho));
  }
  c = checkScenes(syntheticPoints({60.0, 60.0, 60.0, 600.0}), 4, fixed);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_GT(c[3].leftOutError, 0.01);
  for(size_t k = 0; k < 3; ++k)
    EXPECT_LT(c[k].leftOutError, c[3].leftOutError);
}

// calibrate's refusals: a folder given twice (by another spelling too), a
// copy of a folder, a damaged line; an implausible time is no point.
TEST(Calibrate, RefusesWhatWouldCountTwiceOrIsDamaged)
{
  const auto record = [](int k, double mrays) {
    return json{{"schema_version", 1},
                {"scene", "s"},
                {"method", "clusterlib"},
                {"config", {{"k", k}}},
                {"primary_mrays_flat", 10.0},
                {"primary_mrays_two_level", mrays},
                {"flat_nodes_per_primary_ray", 20.0},
                {"flat_triangles_per_primary_ray", 4.0},
                {"two_level_top_nodes_per_primary_ray", 3.0 + k},
                {"two_level_instances_per_primary_ray", 1.0 + k % 3},
                {"two_level_nodes_per_primary_ray", 9.0 + k % 2},
                {"two_level_triangles_per_primary_ray", 6.0}};
  };
  const auto write = [](const std::filesystem::path& folder, const std::string& text) {
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "points.jsonl") << text;
  };
  std::string lines;
  for(int k = 0; k < 6; ++k)
    lines += record(k, 8.0 - k * 0.5).dump() + "\n";
  const std::filesystem::path a = test::scratch("calibrate/a"), copy = test::scratch("calibrate/copy");
  write(a, lines);
  write(copy, lines);
  EXPECT_NE(calibrate({a.string()}).find("primary 6 points, 1 scenes"), std::string::npos);
  const auto refusal = [](const std::vector<std::string>& folders) {
    try
    {
      calibrate(folders);
    }
    catch(const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal({a.string(), a.string() + "/"}).find("is given twice"), std::string::npos);
  EXPECT_NE(refusal({a.string(), (a / ".." / "a").string()}).find("is given twice"), std::string::npos);
  EXPECT_NE(refusal({a.string(), copy.string()}).find("holds a point that"), std::string::npos);
  const std::filesystem::path cut = test::scratch("calibrate/cut");
  write(cut, lines + record(9, 7.0).dump().substr(0, 40));
  EXPECT_NE(refusal({cut.string()}).find("damaged"), std::string::npos);
  EXPECT_NE(refusal({test::scratch("calibrate/none").string()}).find("no points.jsonl"), std::string::npos);
  // 1e-300 Mrays/s is no time a CPU takes: the point is left out, and with
  // the rest too few for a fit the report says so, without NaN.
  std::string slow;
  for(int k = 0; k < 3; ++k)
    slow += record(k, 8.0).dump() + "\n";
  slow += record(5, 1e-300).dump() + "\n";
  const std::filesystem::path odd = test::scratch("calibrate/odd");
  write(odd, slow);
  const std::string report = calibrate({odd.string()});
  EXPECT_NE(report.find("primary 3 points: no fit"), std::string::npos) << report;
  EXPECT_EQ(report.find("nan"), std::string::npos) << report;
}

// Points from points.jsonl records: the flat and the two-level timing of
// each record, scenes indexed in order of appearance.
TEST(Calibrate, PointsIndexScenesInOrder)
{
  auto record = [](const std::string& scene, double instances) {
    return json{{"scene", scene},
                {"primary_mrays_flat", 10.0},
                {"primary_mrays_two_level", 5.0},
                {"flat_nodes_per_primary_ray", 20.0},
                {"flat_triangles_per_primary_ray", 4.0},
                {"two_level_top_nodes_per_primary_ray", 3.0},
                {"two_level_instances_per_primary_ray", instances},
                {"two_level_nodes_per_primary_ray", 9.0},
                {"two_level_triangles_per_primary_ray", 6.0}};
  };
  std::vector<std::string>            scenes;
  const std::vector<CalibrationPoint> p =
      calibrationPoints({record("b", 1.0), record("a", 2.0), record("b", 3.0)}, false, scenes);
  ASSERT_EQ(scenes, (std::vector<std::string>{"b", "a"}));
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].scene, 0u);
  EXPECT_EQ(p[1].scene, 1u);
  EXPECT_EQ(p[2].scene, 0u);
  EXPECT_DOUBLE_EQ(p[0].flat.nodes, 20.0);
  EXPECT_DOUBLE_EQ(p[0].flat.instances, 0.0);
  EXPECT_DOUBLE_EQ(p[0].flat.secondsPerRay, 1e-7);
  EXPECT_DOUBLE_EQ(p[1].twoLevel.instances, 2.0);
  EXPECT_DOUBLE_EQ(p[2].twoLevel.secondsPerRay, 2e-7);
  EXPECT_DOUBLE_EQ(measuredRatio(p[2]), 2.0);
  EXPECT_TRUE(calibrationPoints({record("a", 1.0)}, true, scenes).empty());  // no AO fields
}

}  // namespace
}  // namespace clusterlab
