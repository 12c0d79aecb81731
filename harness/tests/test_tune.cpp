// clusterlab tune: the search on synthetic objectives with known optima, and
// a real tune of a small built-in scene.
#include "base/thread_limit.hpp"
#include "cluster/methods.hpp"
#include "measure/stages.hpp"
#include "report/plots.hpp"
#include "trace/embree_device.hpp"
#include "tune/tune.hpp"
#include "tune/tune_report.hpp"
#include "tune/tune_search.hpp"
#include "tune/verification.hpp"

#include <gtest/gtest.h>
#include <nvcluster/nvcluster.h>

#include <cmath>
#include <set>
#include <stdexcept>

using namespace clusterlab;
using namespace clusterlab::tune;

namespace {

const std::vector<Knob> kCostKnobs = tuneKnobs(ClusterSettings{}, false);

// A bowl with its minimum 0 at (u, o), with a cross term so that the axes
// are not separable.
std::function<Evaluation(const Point&)> bowl(double u, double o)
{
  return [u, o](const Point& p) {
    const double du = p[0] - u, dv = p[1] - o;
    return Evaluation{du * du + 2 * dv * dv + 0.1 * du * dv, true};
  };
}

const Point& bestPoint(const SearchResult& r)
{
  return r.trials.at(r.best).point;
}

}  // namespace

TEST(TuneSearch, StartsAtTheDefaultThenTheCoarseGrid)
{
  const SearchResult r = search(kCostKnobs, 40, bowl(0.4, 0.65));
  ASSERT_GE(r.trials.size(), 16u);
  EXPECT_EQ(r.trials[0].point, (Point{0.1, 0.1}));
  std::set<Point> coarse;
  for(const Trial& t : r.trials)
    if(t.round == 0)
      coarse.insert(t.point);
  EXPECT_EQ(coarse.size(), 16u);  // {0, 0.1, 0.3, 1} squared, the default among them
  for(double u : {0.0, 0.1, 0.3, 1.0})
    for(double o : {0.0, 0.1, 0.3, 1.0})
      EXPECT_TRUE(coarse.count(Point{u, o})) << u << ", " << o;
  EXPECT_LE(r.trials.size(), 40u);
}

TEST(TuneSearch, FindsTheKnownOptimumOfASyntheticObjective)
{
  // Within the default budget, an optimum off the coarse grid, on the 0.005 lattice.
  SearchResult r = search(kCostKnobs, 40, bowl(0.035, 0.005));
  EXPECT_EQ(bestPoint(r), (Point{0.035, 0.005}));
  EXPECT_EQ(r.trials[r.best].evaluation.value, 0.0);
  // With room, an optimum inside a coarse cell is reached exactly.
  r = search(kCostKnobs, 500, bowl(0.255, 0.8));
  EXPECT_NEAR(bestPoint(r)[0], 0.255, 1e-12);
  EXPECT_NEAR(bestPoint(r)[1], 0.8, 1e-12);
  // Beyond the coarse grid's largest value the search extends by doubling.
  r = search(kCostKnobs, 500, bowl(2.5, 0.05));
  EXPECT_NEAR(bestPoint(r)[0], 2.5, 0.011);
  EXPECT_NEAR(bestPoint(r)[1], 0.05, 0.011);
  // At the default the search stops after rounds that improve nothing.
  r = search(kCostKnobs, 500, bowl(0.1, 0.1));
  EXPECT_EQ(r.best, 0u);
  EXPECT_EQ(r.stopped, "no improvement");
}

TEST(TuneSearch, NeverWorseThanTheCoarseGridAndDeterministic)
{
  for(const auto& [u, o] : std::vector<std::pair<double, double>>{{0.4, 0.65}, {0.7, 0.0}, {5.0, 5.0}})
  {
    const SearchResult a = search(kCostKnobs, 40, bowl(u, o)), b = search(kCostKnobs, 40, bowl(u, o));
    ASSERT_EQ(a.trials.size(), b.trials.size());
    for(size_t i = 0; i < a.trials.size(); ++i)
      EXPECT_EQ(a.trials[i].point, b.trials[i].point);
    for(const Trial& t : a.trials)
      EXPECT_LE(a.trials[a.best].evaluation.value, t.evaluation.value);
    EXPECT_LE(a.trials[a.best].evaluation.value, a.trials[a.coarseBest].evaluation.value);
    EXPECT_LT(a.trials[a.best].evaluation.value, a.trials[a.coarseBest].evaluation.value) << u << ", " << o;
  }
}

TEST(TuneSearch, InfeasiblePointsAreNeverBestAndTheBudgetHolds)
{
  // The unconstrained optimum (0.3, 0.3) is forbidden: anything with u > 0.2 is.
  auto constrained = [](const Point& p) {
    Evaluation e = bowl(0.3, 0.3)(p);
    e.feasible   = p[0] <= 0.2;
    return e;
  };
  const SearchResult r = search(kCostKnobs, 30, constrained);
  EXPECT_EQ(r.trials.size(), 30u);
  EXPECT_EQ(r.stopped, "budget");
  EXPECT_TRUE(r.trials[r.best].evaluation.feasible);
  EXPECT_NEAR(bestPoint(r)[0], 0.2, 1e-12);
  for(size_t budget : {1u, 5u})
    EXPECT_EQ(search(kCostKnobs, budget, constrained).trials.size(), budget);
}

TEST(TuneSearch, TiesWithinTheToleranceKeepTheDefault)
{
  // A flat objective whose other points are lower by rounding only (1e-12,
  // as two settings giving the same clusters can be): the default stays the
  // best, so nothing is verified in time for a gain that is not there.
  auto flat = [](double below) {
    return [below](const Point& p) { return Evaluation{p == Point{0.1, 0.1} ? 2.0 : 2.0 - below, true}; };
  };
  EXPECT_EQ(search(kCostKnobs, 20, flat(2e-12)).best, 0u);
  // A real gain, however small above the tolerance, wins.
  const SearchResult r = search(kCostKnobs, 20, flat(1e-6));
  EXPECT_NE(r.best, 0u);
  EXPECT_EQ(r.best, 1u);  // the first point that beats it; later equal ones tie with it
}

TEST(TuneSearch, SizesAreWholeNumbersWithinTheirRange)
{
  const std::vector<Knob> knobs = tuneKnobs(ClusterSettings{}, true);
  ASSERT_EQ(knobs.size(), 3u);
  const SearchResult r = search(knobs, 80, [](const Point& p) {
    const double d = p[2] - 200;
    return Evaluation{d * d + p[0] + p[1], true};
  });
  for(const Trial& t : r.trials)
  {
    EXPECT_EQ(t.point[2], std::round(t.point[2]));
    EXPECT_GE(t.point[2], 8);
    EXPECT_LE(t.point[2], 1024);
  }
  EXPECT_NEAR(bestPoint(r)[2], 200, 8);
  const ClusterSettings s = settingsAt(ClusterSettings{}, knobs, Point{0.2, 0.3, 64});
  EXPECT_EQ(s.maxSize, 64u);
  EXPECT_EQ(s.minSize, 16u);  // 32 of 128: a quarter
  EXPECT_FLOAT_EQ(s.underfill, 0.2f);
  EXPECT_FLOAT_EQ(s.overlap, 0.3f);
}

TEST(Tune, GeometricMeanOfRatios)
{
  EXPECT_DOUBLE_EQ(geometricMeanRatio({2.0}, {4.0}), 0.5);
  EXPECT_NEAR(geometricMeanRatio({1.0, 4.0}, {1.0, 1.0}), 2.0, 1e-12);
  EXPECT_NEAR(geometricMeanRatio({0.5, 2.0}, {1.0, 1.0}), 1.0, 1e-12);
  EXPECT_THROW(geometricMeanRatio({1.0}, {0.0}), std::runtime_error);
  EXPECT_THROW(geometricMeanRatio({NAN}, {1.0}), std::runtime_error);
}

TEST(Tune, PasteableOutputs)
{
  ClusterSettings s;
  s.underfill = 0.25f;
  s.overlap   = 0.175f;
  TuneOptions options;
  options.run.trace.width = 320;
  EXPECT_EQ(runCommandFor("../shared/scenes/bunny.glb", s, options),
            "clusterlab run --scene ../shared/scenes/bunny.glb --min-size 32 --max-size 128 --underfill 0.25 "
            "--overlap 0.175 --width 320");
  EXPECT_EQ(runCommandFor("my scene.glb", s, options).substr(0, 38), "clusterlab run --scene 'my scene.glb' ");
  options.run.viewsGiven = true;
  options.run.views      = 2;
  EXPECT_NE(runCommandFor("city", s, options).find(" --width 320 --views 2"), std::string::npos);
  const std::string initializer = nvclusterInitializer(s);
  EXPECT_EQ(initializer.substr(0, initializer.find("};") + 2),
            "nvcluster_Config config{.minClusterSize = 32u, .maxClusterSize = 128u, .costUnderfill = 0.25f, "
            ".costOverlap = 0.175f};");
  EXPECT_NE(initializer.find("// C++20; in C, start from nvcluster_defaultConfig()"), std::string::npos);
  {
    // The same text as code: it compiles, and the fields left out keep nvcluster's defaults.
    nvcluster_Config config{
        .minClusterSize = 32u, .maxClusterSize = 128u, .costUnderfill = 0.25f, .costOverlap = 0.175f};
    const nvcluster_Config byDefault = nvcluster_defaultConfig();
    EXPECT_EQ(config.maxClusterVertices, byDefault.maxClusterVertices);
    EXPECT_EQ(config.itemVertexCount, byDefault.itemVertexCount);
    EXPECT_EQ(config.preSplitThreshold, byDefault.preSplitThreshold);
    EXPECT_EQ(config.costUnderfill, 0.25f);
  }
  s.underfill = 0.0f;
  EXPECT_NE(nvclusterInitializer(s).find(".costUnderfill = 0.0f,"), std::string::npos);
  s.maxVertices = 64;
  EXPECT_NE(nvclusterInitializer(s).find(".maxClusterSize = 128u, .maxClusterVertices = 64u, .costUnderfill"),
            std::string::npos);
}

TEST(Tune, RefusesBadOptions)
{
  const std::vector<std::pair<std::string, void (*)(TuneOptions&)>> cases{
      {"--scene lists no scene", [](TuneOptions& o) { o.scenes.clear(); }},
      {"--scene lists two scenes named 'city'",
       [](TuneOptions& o) {
         o.scenes = {"city", "terrain", "city"};
       }},
      {"unknown --objective 'ao_ratio'", [](TuneOptions& o) { o.objective = "ao_ratio"; }},
      {"--budget must be 1 to 10000 (got 0)", [](TuneOptions& o) { o.budget = 0; }},
      {"--max-clusters-ratio must be", [](TuneOptions& o) { o.maxClustersRatio = NAN; }},
      {"--width must be 1 to 16384 (got 0)", [](TuneOptions& o) { o.run.trace.width = 0; }},
  };
  for(const auto& [message, change] : cases)
  {
    TuneOptions o;
    o.run.triangles = 2000;
    change(o);
    try
    {
      validateTuneOptions(o);
      ADD_FAILURE() << "accepted: " << message;
    }
    catch(const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// A real tune: a small built-in scene at a tiny image. The best is never
// worse than any coarse point, the default is the first point with score 1,
// every point reached the sink, and the best settings measured again give
// the same objective.
TEST(Tune, RealSceneNeverWorseThanItsCoarseGrid)
{
  TuneOptions options;
  options.scenes              = {"city"};
  options.run.triangles       = 3000;
  options.run.trace.width     = 48;
  options.run.trace.height    = 36;
  options.run.trace.aoSamples = 2;
  options.run.trace.threads   = 2;
  options.budget              = 24;
  size_t            sunk      = 0;
  std::string       lastMethod;
  const TuneOutcome outcome =
      tuneScenes(options, [&](const std::string& scene, const MethodResult& r, const FlatFigures&) {
        EXPECT_EQ(scene, "city");
        ++sunk;
        lastMethod = r.method;
      });
  ASSERT_FALSE(outcome.points.empty());
  EXPECT_LE(outcome.points.size(), 24u);
  EXPECT_EQ(sunk, outcome.points.size() + 3);  // and morton, index and meshopt; never the verification's rounds
  EXPECT_EQ(lastMethod, "meshopt");
  EXPECT_DOUBLE_EQ(outcome.points[0].evaluation.value, 1.0);
  EXPECT_FLOAT_EQ(outcome.points[0].settings.underfill, 0.1f);
  EXPECT_FLOAT_EQ(outcome.points[0].settings.overlap, 0.1f);
  ASSERT_NE(outcome.best, kNone);
  const TunePoint& best = outcome.points[outcome.best];
  for(const TunePoint& p : outcome.points)
  {
    if(p.round == 0)
    {
      EXPECT_LE(best.evaluation.value, p.evaluation.value);
    }
  }
  EXPECT_LE(best.evaluation.value, outcome.points[outcome.coarseBest].evaluation.value);
  EXPECT_NEAR(best.evaluation.value, best.scenes[0].objective / outcome.points[0].scenes[0].objective, 1e-12);

  RunOptions run = options.run;
  run.scene      = "city";
  run.images     = false;
  run.cluster    = best.settings;
  const ThreadLimit   limit(2);
  const PreparedScene scene = prepareScene(run);
  EmbreeDevice        device(2, "");
  const FlatReference flat  = measureFlat(device, scene, run.trace, false);
  const MethodResult  again = measureMethod(device, scene, flat, *findMethod("clusterlib"), run);
  EXPECT_DOUBLE_EQ(objectiveValue(again, flat.figures, options.objective), best.scenes[0].objective);
}

// The pictures' runner finds the script and reports a failure as one line saying why, no throw.
TEST(SweepPlots, FindsTheScriptAndFailsSoftly)
{
  EXPECT_NE(plotScriptPath().find("plot_sweep.py"), std::string::npos);
  const std::string said = drawSweepPlots("/no/such/folder", "pierced_per_ao_ray");
  EXPECT_EQ(said.rfind("pictures skipped: ", 0), 0u) << said;
  EXPECT_EQ(said.find('\n'), std::string::npos) << said;
}

// The verification's rule (tune/verification.hpp) on synthetic timings.
TEST(TuneVerification, SignTestTails)
{
  using namespace clusterlab::tune;
  // Binomial tails, by hand: 5-0: 2 * 1/32; 4-1: 2 * (1 + 5)/32; 3-2: capped at 1;
  // 8-2: 2 * (1 + 10 + 45)/1024.
  EXPECT_DOUBLE_EQ(signTestP(5, 0), 0.0625);
  EXPECT_DOUBLE_EQ(signTestP(1, 4), 0.375);
  EXPECT_DOUBLE_EQ(signTestP(3, 2), 1.0);
  EXPECT_DOUBLE_EQ(signTestP(8, 2), 112.0 / 1024.0);
  EXPECT_DOUBLE_EQ(signTestP(0, 0), 1.0);
}

// Synthetic rounds: round r of `pattern` is won ('1': the best's throughput
// ratio above the default's), lost ('0') or tied ('=').
static std::pair<std::vector<double>, std::vector<double>> rounds(const std::string& pattern)
{
  std::vector<double> defaults, best;
  for(size_t r = 0; r < pattern.size(); ++r)
  {
    defaults.push_back(0.70 + 0.001 * double(r % 3));
    best.push_back(defaults.back() + (pattern[r] == '1' ? 0.05 : pattern[r] == '0' ? -0.05 : 0.0));
  }
  return {defaults, best};
}

TEST(TuneVerification, TheSequentialRuleDecides)
{
  using namespace clusterlab::tune;
  // By hand, with s = 0.8, alpha 0.05, beta 0.1: a win adds ln 1.6 = 0.470,
  // a loss ln 0.4 = -0.916; "faster" at ln 18 = 2.890, "no difference" with
  // both at or below ln(0.1/0.95) = -2.251.
  // Clearly faster: 6 wins (2.820) are not enough, 7 (3.290) are.
  auto [d6, b6] = rounds("111111");
  EXPECT_FALSE(sequentialVerdict(d6, b6).decided);
  EXPECT_EQ(sequentialVerdict(d6, b6).verdict, "cannot tell");
  auto [d7, b7]        = rounds("1111111");
  const Verdict faster = sequentialVerdict(d7, b7);
  EXPECT_TRUE(faster.decided);
  EXPECT_EQ(faster.verdict, "faster");
  EXPECT_EQ(faster.wins, 7u);
  // 9 wins and 1 loss: 9 * 0.470 - 0.916 = 3.314, faster; 8-1: 2.844, not yet.
  auto [d81, b81] = rounds("111101111");
  EXPECT_FALSE(sequentialVerdict(d81, b81).decided);
  auto [d91, b91] = rounds("1111011111");
  EXPECT_EQ(sequentialVerdict(d91, b91).verdict, "faster");
  // Clearly slower: the mirror.
  auto [ds, bs] = rounds("0000000");
  EXPECT_EQ(sequentialVerdict(ds, bs).verdict, "slower");
  // Indistinguishable: 5-5 puts both at 5 * (0.470 - 0.916) = -2.231, just
  // above -2.251; 6-6 (-2.677) decides "no difference".
  auto [d55, b55] = rounds("1010101010");
  EXPECT_FALSE(sequentialVerdict(d55, b55).decided);
  auto [d66, b66]     = rounds("101010101010");
  const Verdict level = sequentialVerdict(d66, b66);
  EXPECT_TRUE(level.decided);
  EXPECT_EQ(level.verdict, "no difference");
  // Ties are dropped: they move neither way.
  auto [dt, bt] = rounds("1111111===");
  EXPECT_EQ(sequentialVerdict(dt, bt).ties, 3u);
  EXPECT_EQ(sequentialVerdict(dt, bt).verdict, "faster");
  // The cap: undecided after 4-1, the verdict says how many more rounds the
  // rule would need at a share of 0.8: the ratio is 4 * 0.470 - 0.916 =
  // 0.964, its step 0.8 * 0.470 + 0.2 * -0.916 = 0.193, so (2.890 - 0.964) /
  // 0.193 = 9.996, 10 rounds.
  auto [dc, bc]          = rounds("11011");
  const Verdict atTheCap = sequentialVerdict(dc, bc);
  EXPECT_FALSE(atTheCap.decided);
  EXPECT_EQ(atTheCap.verdict, "cannot tell");
  EXPECT_EQ(atTheCap.roundsMore, 10u);
  // 3-2: both ratios fall, toward "no difference". "Faster" is at
  // 3 * 0.470 - 2 * 0.916 = -0.423 with a step of 0.6 * 0.470 + 0.4 * -0.916
  // = -0.085: (-0.423 + 2.251) / 0.085 = 21.6; "slower" (-1.809, step -0.362)
  // needs 1.2. The later one counts: 22.
  auto [d32, b32] = rounds("11100");
  EXPECT_EQ(sequentialVerdict(d32, b32).roundsMore, 22u);
  EXPECT_EQ(sequentialVerdict({}, {}).roundsMore, 0u);
}

TEST(TuneVerification, TheDecisionLine)
{
  using namespace clusterlab::tune;
  const auto verdict = [](const char* v) {
    Verdict x;
    x.verdict = v;
    x.decided = std::string(v) != "cannot tell";
    return x;
  };
  EXPECT_EQ(decisionOf({verdict("faster"), verdict("faster")}), "take the best");
  EXPECT_EQ(decisionOf({verdict("faster"), verdict("slower")}), "keep the default");
  EXPECT_EQ(decisionOf({verdict("no difference"), verdict("no difference")}), "keep the default");
  EXPECT_EQ(decisionOf({verdict("faster"), verdict("cannot tell")}), "cannot tell");
  EXPECT_EQ(decisionOf({verdict("no difference"), verdict("cannot tell")}), "cannot tell");
  EXPECT_EQ(decisionOf({}), "cannot tell");
}
