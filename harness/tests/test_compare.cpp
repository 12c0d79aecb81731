// clusterlab compare: result sets built as run.json-like files in scratch
// folders, judged through runCompare (the command without its command line).
#include "base/float_text.hpp"
#include "compare/compare.hpp"
#include "compare/compare_input.hpp"
#include "compare/compare_metrics.hpp"
#include "report/run_report.hpp"
#include "test_scratch.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace clusterlab;

// A run.json `methods` entry with plausible figures.
json methodEntry(const std::string& method)
{
  return {{"method", method},
          {"config", {{"max_size", 128}}},
          {"cluster_count", 200},
          {"fill", 0.8},
          {"sa_ratio", 3.5},
          {"overlap_ratio", 0.4},
          {"sah_cost_ratio", 1.2},
          {"pierced_per_primary_ray", 2.5},
          {"pierced_per_ao_ray", 1.5},
          {"cost_ratio_primary", 1.3},
          {"cost_ratio_ao", 1.25},
          {"hit_agreement", 0.999},
          {"visits_per_primary_ray", 3.0},
          {"visits_per_ao_ray", 2.0},
          {"clustering_seconds", 0.01},
          {"primary_ratio", 0.9},
          {"ao_ratio", 0.8}};
}

json runWith(const std::string& scene, const std::vector<json>& methods, int schema = 1)
{
  return {{"schema_version", schema}, {"scene", {{"name", scene}}}, {"methods", methods}};
}

// Writes `run` as FOLDER/run.json under this test's scratch folder.
std::string writeRun(const std::string& folder, const json& run)
{
  const fs::path dir = test::scratch(::testing::UnitTest::GetInstance()->current_test_info()->name()) / folder;
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << run.dump(2);
  return dir.string();
}

struct Outcome
{
  int         code;
  std::string out, err;
};

Outcome compare(const std::string& base, const std::string& fresh, std::vector<std::string> tolerances = {},
                std::vector<std::string> gate = {})
{
  const CompareOptions options{
      .base = base, .fresh = fresh, .tolerances = std::move(tolerances), .gate = std::move(gate)};
  std::ostringstream out, err;
  const int          code = runCompare(options, out, err);
  return {code, out.str(), err.str()};
}

// A line of the terminal output that starts with `verdict` and names
// `metric`: a table row of a gated metric, or a point's line of reported ones.
bool listed(const std::string& out, const std::string& verdict, const std::string& metric)
{
  std::istringstream lines(out);
  for(std::string line; std::getline(lines, line);)
    if(line.rfind(verdict, 0) == 0 && (line + " ").find(" " + metric + " ") != std::string::npos)
      return true;
  return false;
}

TEST(Compare, IdenticalInputsPass)
{
  const std::string base = writeRun("base", runWith("terrain", {methodEntry("clusterlib"), methodEntry("morton")}));
  const Outcome     r    = compare(base, base);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 point(s) matched, 0 regression(s)"), std::string::npos) << r.out;
}

// How the timing was repeated is no condition of the counts: runs that
// differ only in it are not noted as measured differently; a different
// image size is.
TEST(Compare, TimingRepeatsAreNoConditionOfTheCounts)
{
  json base           = runWith("terrain", {methodEntry("clusterlib")});
  base["settings"]    = {{"width", 96}, {"repeats", 1}, {"repeat_until", 0.0}, {"max_repeats", 30}};
  json fresh          = base;
  fresh["settings"]   = {{"width", 96}, {"repeats", 3}, {"repeat_until", 0.01}, {"max_repeats", 12}};
  const std::string b = writeRun("base", base);
  Outcome           r = compare(b, writeRun("fresh", fresh));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("measured differently"), std::string::npos) << r.out;
  fresh["settings"]["width"] = 128;
  r                          = compare(b, writeRun("wider", fresh));
  EXPECT_NE(r.out.find("measured differently"), std::string::npos) << r.out;
}

TEST(Compare, WorseBeyondToleranceFailsNamingMetricAndPoint)
{
  json worse          = methodEntry("clusterlib");
  worse["sa_ratio"]   = 3.5 * 1.01;
  const std::string b = writeRun("base", runWith("terrain", {methodEntry("clusterlib"), methodEntry("morton")}));
  const std::string n = writeRun("new", runWith("terrain", {worse, methodEntry("morton")}));
  const Outcome     r = compare(b, n);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(listed(r.out, "REGRESSED", "sa_ratio")) << r.out;
  EXPECT_NE(r.out.find("terrain clusterlib"), std::string::npos) << r.out;
  EXPECT_FALSE(listed(r.out, "REGRESSED", "fill")) << r.out;
  // Regressions come first: the table's first row is the regression.
  const size_t header = r.out.find("verdict");
  ASSERT_NE(header, std::string::npos);
  EXPECT_EQ(r.out.find("REGRESSED", header), r.out.find('\n', header) + 1) << r.out;
}

TEST(Compare, EachDirectionIsPerMetric)
{
  // Lower fill and lower hit agreement are worse; higher pierced counts are.
  for(const auto& [metric, factor] : std::vector<std::pair<std::string, double>>{
          {"fill", 0.99}, {"hit_agreement", 0.99}, {"pierced_per_ao_ray", 1.01}, {"overlap_ratio", 1.01}})
  {
    json worse      = methodEntry("clusterlib");
    worse[metric]   = worse[metric].get<double>() * factor;
    const Outcome r = compare(writeRun("base", runWith("terrain", {methodEntry("clusterlib")})),
                              writeRun("new", runWith("terrain", {worse})));
    EXPECT_EQ(r.code, 1) << metric << "\n" << r.out;
    EXPECT_TRUE(listed(r.out, "REGRESSED", metric)) << r.out;
  }
}

TEST(Compare, BetterOrEqualMetricsPass)
{
  json better                       = methodEntry("clusterlib");
  better["fill"]                    = 0.9;
  better["sa_ratio"]                = 3.0;
  better["pierced_per_primary_ray"] = 2.0;
  better["hit_agreement"]           = 1.0;
  const Outcome r                   = compare(writeRun("base", runWith("terrain", {methodEntry("clusterlib")})),
                                              writeRun("new", runWith("terrain", {better})));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(listed(r.out, "ok (gated)", "sa_ratio")) << r.out;
  EXPECT_TRUE(listed(r.out, "ok (gated)", "fill")) << r.out;
}

TEST(Compare, TimingAndVisitsChangesAreReportedNeverFail)
{
  json slower                      = methodEntry("clusterlib");
  slower["clustering_seconds"]     = 10.0;
  slower["primary_ratio"]          = 0.1;
  slower["visits_per_primary_ray"] = 30.0;
  slower["cluster_count"]          = 400;
  const Outcome r                  = compare(writeRun("base", runWith("terrain", {methodEntry("clusterlib")})),
                                             writeRun("new", runWith("terrain", {slower})));
  EXPECT_EQ(r.code, 0) << r.out;
  for(const char* metric : {"clustering_seconds", "primary_ratio", "visits_per_primary_ray", "cluster_count"})
    EXPECT_TRUE(listed(r.out, "reported", metric)) << metric << "\n" << r.out;
}

TEST(Compare, APointMissingInNewFailsUnlessAllowed)
{
  const std::string reference = test::scratch("reference_set").string();
  fs::remove_all(reference);
  const std::string base = writeRun("reference/terrain", runWith("terrain", {methodEntry("clusterlib")}));
  writeRun("reference/bunny", runWith("bunny", {methodEntry("clusterlib")}));
  const std::string fresh = writeRun("new", runWith("terrain", {methodEntry("clusterlib"), methodEntry("meshopt")}));
  const Outcome     r     = compare(fs::path(base).parent_path().string(), fresh);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("1 point(s) matched"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("missing in NEW: bunny clusterlib"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("only in NEW: terrain meshopt"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RESULT: failed: 1 point(s) of BASE missing in NEW"), std::string::npos) << r.out;

  CompareOptions     allowing{.base = fs::path(base).parent_path().string(), .fresh = fresh, .allowMissing = true};
  std::ostringstream out, err;
  EXPECT_EQ(runCompare(allowing, out, err), 0) << out.str() << err.str();
  EXPECT_NE(out.str().find("only in BASE (allowed by --allow-missing): bunny clusterlib"), std::string::npos)
      << out.str();
}

// A gated metric no measurement can give, in either side, or null in BASE:
// the input is unusable (exit 2), never judged.
TEST(Compare, GatedMetricsOutsideTheirDomainAreUnusable)
{
  struct Case
  {
    const char*    metric;
    nlohmann::json value;
    bool           inBase;
  };
  for(const Case& c : {Case{"sa_ratio", -0.5, false}, Case{"pierced_per_ao_ray", -1, true}, Case{"fill", 2.0, false},
                       Case{"hit_agreement", 2, true}, Case{"fill", nullptr, true}})
  {
    json bad        = methodEntry("clusterlib");
    bad[c.metric]   = c.value;
    const Outcome r = compare(writeRun("domain_base", runWith("terrain", {c.inBase ? bad : methodEntry("clusterlib")})),
                              writeRun("domain_new", runWith("terrain", {c.inBase ? methodEntry("clusterlib") : bad})));
    EXPECT_EQ(r.code, 2) << c.metric << " " << c.value << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.metric), std::string::npos) << r.err;
  }
}

TEST(Compare, SchemaVersionsOtherThanThisBuildsAreUnusable)
{
  for(const json& version : {json(2), json(4294967297ull), json(-1)})
  {
    json run              = runWith("terrain", {methodEntry("clusterlib")});
    run["schema_version"] = version;
    const Outcome r =
        compare(writeRun("schema_base", runWith("terrain", {methodEntry("clusterlib")})), writeRun("schema_new", run));
    EXPECT_EQ(r.code, 2) << version << "\n" << r.out;
    EXPECT_NE(r.err.find("schema"), std::string::npos) << r.err;
  }
}

TEST(Compare, ConfigIsPartOfThePoint)
{
  json other                  = methodEntry("clusterlib");
  other["config"]["max_size"] = 64;
  const Outcome r             = compare(writeRun("base", runWith("terrain", {methodEntry("clusterlib")})),
                                        writeRun("new", runWith("terrain", {other})));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("no point of BASE matches"), std::string::npos) << r.err;
}

TEST(Compare, IgnoreConfigComparesTwoKnobSettings)
{
  json other                  = methodEntry("clusterlib");
  other["config"]["max_size"] = 64;
  other["fill"]               = 0.7;
  const std::string  b        = writeRun("base", runWith("terrain", {methodEntry("clusterlib")}));
  const std::string  n        = writeRun("new", runWith("terrain", {other}));
  std::ostringstream out, err;
  CompareOptions     options{.base = b, .fresh = n};
  options.ignoreConfig = true;
  EXPECT_EQ(runCompare(options, out, err), 1) << out.str() << err.str();
  EXPECT_TRUE(listed(out.str(), "REGRESSED", "fill")) << out.str();
}

TEST(Compare, TwoPointsWithOneKeyAreUnusable)
{
  const std::string b = writeRun("base", runWith("terrain", {methodEntry("clusterlib"), methodEntry("clusterlib")}));
  const Outcome     r = compare(b, b);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("a second point"), std::string::npos) << r.err;
}

TEST(Compare, DifferentRunSettingsAreNoted)
{
  json small = runWith("terrain", {methodEntry("clusterlib")}), large = small;
  small["settings"]                 = {{"width", 96}, {"height", 72}, {"embree_config", ""}};
  large["settings"]                 = {{"width", 256}, {"height", 72}, {"embree_config", "isa=sse4.2"}};
  json same                         = small;
  same["settings"]["embree_config"] = "isa=avx2";  // Embree's own choice only: not noted
  const std::string b               = writeRun("base", small);
  const Outcome     r               = compare(b, writeRun("new", large));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("note: terrain clusterlib"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"width\":256"), std::string::npos) << r.out;
  EXPECT_EQ(compare(b, writeRun("same", same)).out.find("note:"), std::string::npos);
}

TEST(Compare, MixedSchemaVersionsAreUnusable)
{
  const Outcome r = compare(writeRun("base", runWith("terrain", {methodEntry("clusterlib")}, 1)),
                            writeRun("new", runWith("terrain", {methodEntry("clusterlib")}, 2)));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("schema"), std::string::npos) << r.err;
}

TEST(Compare, UnreadableInputIsUnusable)
{
  const std::string base = writeRun("base", runWith("terrain", {methodEntry("clusterlib")}));
  EXPECT_EQ(compare(base, base + "/no-such-folder").code, 2);
  std::ofstream(fs::path(base) / "broken.json") << "{ not json";
  const Outcome r = compare(base, base + "/broken.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
}

TEST(Compare, DeeplyNestedInputIsUnusableNotACrash)
{
  // nlohmann's parser recurses: 100,000 nested arrays would overflow the
  // stack if they reached it.
  const std::string base    = writeRun("base", runWith("terrain", {methodEntry("clusterlib")}));
  const fs::path    hostile = fs::path(base) / "deep.json";
  std::ofstream(hostile) << std::string(100000, '[') << std::string(100000, ']');
  const Outcome r = compare(base, hostile.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nested deeper than"), std::string::npos) << r.err;
}

TEST(Compare, ToleranceOverrideWorks)
{
  json moved                       = methodEntry("clusterlib");
  moved["pierced_per_primary_ray"] = 2.5 * 1.01;
  const std::string b              = writeRun("base", runWith("terrain", {methodEntry("clusterlib")}));
  const std::string n              = writeRun("new", runWith("terrain", {moved}));
  EXPECT_EQ(compare(b, n).code, 1);
  EXPECT_EQ(compare(b, n, {"pierced_per_primary_ray=0.02"}).code, 0);
  EXPECT_EQ(compare(b, n, {"pierced_per_primary_ray=0.005"}).code, 1);
  EXPECT_EQ(compare(b, n, {"no_such_metric=0.1"}).code, 2);
  EXPECT_EQ(compare(b, n, {"clustering_seconds=0.1"}).code, 2);  // reported, not gated
  EXPECT_EQ(compare(b, n, {"pierced_per_primary_ray=-1"}).code, 2);
}

TEST(Compare, DefaultPiercedToleranceAllowsAnIsaPixel)
{
  // doc/run.md: the exact counts move by ~4e-5 relative between ISAs.
  json moved                       = methodEntry("clusterlib");
  moved["pierced_per_primary_ray"] = 2.5 * (1.0 + 4e-5);
  const Outcome r                  = compare(writeRun("base", runWith("terrain", {methodEntry("clusterlib")})),
                                             writeRun("new", runWith("terrain", {moved})));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(listed(r.out, "ok (gated)", "pierced_per_primary_ray")) << r.out;
}

TEST(Compare, LostGatedFigureIsARegression)
{
  json lost = methodEntry("clusterlib");
  lost.erase("sah_cost_ratio");
  const Outcome r = compare(writeRun("base", runWith("terrain", {methodEntry("clusterlib")})),
                            writeRun("new", runWith("terrain", {lost})));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(listed(r.out, "REGRESSED", "sah_cost_ratio")) << r.out;
}

TEST(Compare, SweepPointsJsonlIsAccepted)
{
  const std::string base  = writeRun("base", runWith("terrain", {methodEntry("clusterlib")}));
  const fs::path    sweep = fs::path(base).parent_path() / "sweep";
  fs::create_directories(sweep);
  json point              = methodEntry("clusterlib");
  point["scene"]          = "terrain";
  point["schema_version"] = 1;
  point["fill"]           = 0.5;
  std::ofstream(sweep / "points.jsonl") << point.dump() << "\n";
  const Outcome r = compare(base, sweep.string());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(listed(r.out, "REGRESSED", "fill")) << r.out;
}

TEST(Compare, WritesJsonAndMarkdownOnlyOnRequest)
{
  json worse              = methodEntry("clusterlib");
  worse["sah_cost_ratio"] = 2.0;
  const std::string  b    = writeRun("base", runWith("terrain", {methodEntry("clusterlib")}));
  const std::string  n    = writeRun("new", runWith("terrain", {worse}));
  std::ostringstream out, err;
  EXPECT_EQ(runCompare({.base = b, .fresh = n}, out, err), 1);
  EXPECT_FALSE(fs::exists(fs::path(n) / "compare.json"));  // NEW, a results folder, is left as it was
  const fs::path md   = test::scratch("compare_md") / "gate.md";
  const fs::path file = test::scratch("compare_md") / "compare.json";
  fs::create_directories(md.parent_path());
  EXPECT_EQ(runCompare({.base = b, .fresh = n, .markdownFile = md.string(), .jsonFile = file.string()}, out, err), 1);
  const json written = json::parse(std::ifstream(file));
  EXPECT_TRUE(written["regressed"].get<bool>());
  ASSERT_FALSE(written["changes"].empty());
  EXPECT_EQ(written["changes"][0]["metric"], "sah_cost_ratio");
  std::stringstream markdown;
  markdown << std::ifstream(md).rdbuf();
  EXPECT_NE(markdown.str().find("| REGRESSED | sah_cost_ratio |"), std::string::npos) << markdown.str();
}

TEST(Compare, TheTableGatesTheExactCountsNotEmbreesVisits)
{
  const std::vector<std::string> reportedOnly{"visits_per_primary_ray", "visits_per_ao_ray", "clustering_seconds",
                                              "primary_ratio",          "ao_ratio",          "cluster_count"};
  for(const MetricRule& rule : compareMetrics())
  {
    const std::string name = rule.name;
    if(std::find(reportedOnly.begin(), reportedOnly.end(), name) != reportedOnly.end())
    {
      EXPECT_FALSE(rule.gated) << name;
    }
    if(name.rfind("pierced_per_", 0) == 0)
    {
      EXPECT_TRUE(rule.gated && rule.tolerance >= 1e-4 && rule.tolerance < 1e-3) << name;
    }
  }
}

}  // namespace

// A sweep's line (run_report.cpp's pointJson) is a point compare reads back:
// its scene, method, config and figures.
TEST(Compare, PointJsonIsReadAsAPoint)
{
  MethodResult result;
  result.method = "clusterlib";
  result.config = {{"max_size", uint32_t(64)}, {"underfill", 0.25f}};
  result.clusters.emplace();
  result.clusters->metrics.basic.saRatio = 3.25;
  const FlatFigures flat;
  const fs::path    file = test::scratch("point_json") / "points.jsonl";
  fs::create_directories(file.parent_path());
  const std::string line = pointJson("bunny", result, flat);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  std::ofstream(file) << line << "\n" << pointJson("city", result, flat) << "\n";

  const PointSet set = loadPoints(file.string());
  ASSERT_EQ(set.points.size(), 2u);
  EXPECT_EQ(set.points[0].scene, "bunny");
  EXPECT_EQ(set.points[1].scene, "city");
  EXPECT_EQ(set.points[0].method, "clusterlib");
  EXPECT_EQ(set.points[0].config["max_size"], 64);
  EXPECT_EQ(set.points[0].config["underfill"], 0.25);
  EXPECT_EQ(set.points[0].fields["sa_ratio"], 3.25);
  EXPECT_EQ(set.schemaVersions, std::vector<int>{1});
}

// --gate chooses the gated metrics that decide: a knob change that worsens
// fill but lowers the pierced count passes when judged on the pierced count,
// fails when every gated metric decides, and fill is still reported.
TEST(Compare, GateChoosesTheDecidingMetrics)
{
  json tuned                  = methodEntry("clusterlib");
  tuned["fill"]               = tuned["fill"].get<double>() * 0.8;
  tuned["pierced_per_ao_ray"] = tuned["pierced_per_ao_ray"].get<double>() * 0.5;
  const std::string b         = writeRun("gate_base", runWith("terrain", {methodEntry("clusterlib")}));
  const std::string n         = writeRun("gate_new", runWith("terrain", {tuned}));
  const Outcome     all       = compare(b, n);
  EXPECT_EQ(all.code, 1) << all.out;
  EXPECT_TRUE(listed(all.out, "REGRESSED", "fill")) << all.out;
  const Outcome onCost = compare(b, n, {}, {"pierced_per_ao_ray"});
  EXPECT_EQ(onCost.code, 0) << onCost.out << onCost.err;
  EXPECT_NE(onCost.out.find("fill"), std::string::npos) << onCost.out;  // reported, not hidden
  EXPECT_FALSE(listed(onCost.out, "REGRESSED", "fill")) << onCost.out;
  EXPECT_EQ(compare(b, n, {}, {"pierced_per_ao_ray,fill"}).code, 1);
  const Outcome bad = compare(b, n, {}, {"ao_ratio"});  // a timing never gates
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--gate 'ao_ratio': not a gated metric"), std::string::npos) << bad.err;
}

// What the issue asked for, in its words: fill worsens, the two-level cost
// improves; gated on cost the change passes, gated on everything it fails.
TEST(Compare, ATuningPassesWhenGatedOnItsCost)
{
  json tuned             = methodEntry("clusterlib");
  tuned["fill"]          = tuned["fill"].get<double>() * 0.8;
  tuned["cost_ratio_ao"] = tuned["cost_ratio_ao"].get<double>() * 0.7;
  const std::string b    = writeRun("tuning_base", runWith("terrain", {methodEntry("clusterlib")}));
  const std::string n    = writeRun("tuning_new", runWith("terrain", {tuned}));
  EXPECT_EQ(compare(b, n).code, 1);
  EXPECT_EQ(compare(b, n, {}, {"cost_ratio_ao"}).code, 0);
}

// Timing changes show both sides' ranges when both were repeated.
TEST(Compare, RepeatedTimingsShowTheirRanges)
{
  json a = methodEntry("clusterlib"), b = methodEntry("clusterlib");
  a["spread"]["ao_ratio"] = {{"n", 3}, {"min", 0.75}, {"max", 0.85}};
  b["ao_ratio"]           = 0.9;
  b["spread"]["ao_ratio"] = {{"n", 3}, {"min", 0.88}, {"max", 0.93}};
  const Outcome both =
      compare(writeRun("ranges_base", runWith("terrain", {a})), writeRun("ranges_new", runWith("terrain", {b})));
  EXPECT_NE(both.out.find("ao_ratio +12.50% (0.75-0.85 -> 0.88-0.93)"), std::string::npos) << both.out;
  b["spread"]["ao_ratio"]["n"] = 1;  // one pass: no range to show
  const Outcome one =
      compare(writeRun("ranges_base1", runWith("terrain", {a})), writeRun("ranges_new1", runWith("terrain", {b})));
  EXPECT_NE(one.out.find("ao_ratio +12.50%"), std::string::npos) << one.out;
  EXPECT_EQ(one.out.find("0.88-0.93"), std::string::npos) << one.out;
}

// Comparing two knob settings (--ignore-config) shows both configs as
// knob=value pairs, floats as the float32 they were; changes have at most
// two decimals; the Markdown names no absolute path.
TEST(Compare, TwoSettingsShowTheirConfigsReadably)
{
  json a = methodEntry("clusterlib"), b = methodEntry("clusterlib");
  a["config"]           = {{"cost_overlap", double(0.1f)}, {"max_size", 128}};
  b["config"]           = {{"cost_overlap", double(0.3f)}, {"max_size", 128}};
  b["sa_ratio"]         = a["sa_ratio"].get<double>() * 1.123456;
  const std::string  bp = writeRun("settings_base", runWith("terrain", {a}));
  const std::string  np = writeRun("settings_new", runWith("terrain", {b}));
  const fs::path     md = fs::absolute(test::scratch("settings_md") / "gate.md");
  std::ostringstream out, err;
  fs::create_directories(md.parent_path());
  CompareOptions options{.base = fs::absolute(bp).string(), .fresh = fs::absolute(np).string(), .markdownFile = md};
  options.ignoreConfig = true;
  EXPECT_EQ(runCompare(options, out, err), 1) << err.str();
  EXPECT_NE(out.str().find("BASE cost_overlap=0.1 max_size=128; NEW cost_overlap=0.3 max_size=128"), std::string::npos)
      << out.str();
  EXPECT_EQ(out.str().find("0.30000001"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("+12.35%"), std::string::npos) << out.str();
  std::stringstream markdown;
  markdown << std::ifstream(md).rdbuf();
  EXPECT_EQ(markdown.str().find(fs::current_path().string()), std::string::npos) << markdown.str();
  EXPECT_EQ(markdown.str().find("`/"), std::string::npos) << markdown.str();
}

TEST(Compare, PointsAreNamedWithTidyConfigs)
{
  json a        = methodEntry("clusterlib");
  a["config"]   = {{"cost_overlap", double(0.3f)}, {"adjacency", "none"}, {"max_size", 128}};
  json b        = a;
  b["sa_ratio"] = a["sa_ratio"].get<double>() * 1.5;
  const Outcome r =
      compare(writeRun("tidy_base", runWith("terrain", {a})), writeRun("tidy_new", runWith("terrain", {b})));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("terrain clusterlib adjacency=none cost_overlap=0.3 max_size=128"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0.30000001"), std::string::npos) << r.out;
}

TEST(FloatText, ConfigValuesAsPeopleReadThem)
{
  EXPECT_EQ(configValueText(json(double(0.3f))), "0.3");
  EXPECT_EQ(configValueText(json(double(0.015f))), "0.015");
  EXPECT_EQ(configValueText(json(128)), "128");
  EXPECT_EQ(configValueText(json("edges")), "edges");
  EXPECT_EQ(configValueText(json(true)), "true");
  EXPECT_EQ(configText(json::object()), "(no config)");
  EXPECT_EQ(configText(json{{"b", double(1.75f)}, {"a", 2}}), "a=2 b=1.75");
}

// --json writes beside the file and renames: a symlink named compare.json
// is replaced, the file it pointed to (another run's run.json) untouched.
TEST(Compare, JsonIsNeverWrittenThroughASymlink)
{
  const std::string b      = writeRun("base", runWith("terrain", {methodEntry("clusterlib")}));
  const std::string n      = writeRun("new", runWith("terrain", {methodEntry("clusterlib")}));
  const fs::path    victim = fs::path(b) / "run.json", link = fs::path(n) / "compare.json";
  std::ifstream     before(victim);
  const std::string kept((std::istreambuf_iterator<char>(before)), std::istreambuf_iterator<char>());
  fs::remove(link);
  fs::create_symlink(victim, link);
  std::ostringstream out, err;
  EXPECT_EQ(runCompare({.base = b, .fresh = n, .jsonFile = link.string()}, out, err), 0) << err.str();
  std::ifstream     after(victim);
  const std::string now((std::istreambuf_iterator<char>(after)), std::istreambuf_iterator<char>());
  EXPECT_EQ(now, kept);
  EXPECT_FALSE(fs::is_symlink(link));
  EXPECT_TRUE(nlohmann::json::parse(std::ifstream(link)).contains("matched"));
}
