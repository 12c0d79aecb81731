// The three structures: hit agreement of flat, two-level and counting on
// every scene and method, deterministic visit counts, known answers.
#include "cluster/methods.hpp"
#include "measure/stages.hpp"
#include "test_support.hpp"
#include "trace/ray_queries.hpp"
#include "trace/tracing.hpp"
#include "trace/views.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;

TEST(Structures, HitsAgreeOnBuiltinScenes)
{
  // runClusterlab() checks every primary ray of flat against two-level and
  // counting and throws on any disagreement; each scene and method must pass.
  for(const BuiltinScene& scene : builtinScenes())
  {
    SCOPED_TRACE(scene.name);
    RunOptions o;
    o.scene     = scene.name;
    o.triangles = 30000;
    o.methods   = {"clusterlib", "morton", "index", "random", "meshopt"};
    o.trace     = smallTrace();
    o.views     = 3;
    o.images    = false;
    o.out       = scratch(std::string("agree_") + scene.name).string();
    ASSERT_NO_THROW(runClusterlab(o));
    std::ifstream in(fs::path(o.out) / "run.json");
    const auto    run = nlohmann::json::parse(in);
    for(const auto& m : run["methods"])
      EXPECT_EQ(m["hit_agreement"].get<double>(), 1.0) << m["method"];
  }
}

TEST(Structures, HitsAgreeWithPackets)
{
  // Packets of 4, 8 and 16 (primary and AO) give the same hits and AO as
  // single rays, through a whole run.
  RunOptions single;
  single.scene         = "city";
  single.triangles     = 30000;
  single.methods       = {"clusterlib", "morton"};
  single.trace         = smallTrace(90);
  single.trace.packets = 1;
  single.images        = false;
  single.out           = scratch("agree_single").string();
  ASSERT_NO_THROW(runClusterlab(single));
  std::ifstream b(fs::path(single.out) / "run.json");
  const auto    rb = nlohmann::json::parse(b);
  for(uint32_t width : {4u, 8u, 16u})
  {
    RunOptions o    = single;
    o.trace.packets = width;
    o.out           = scratch("agree_packets_" + std::to_string(width)).string();
    ASSERT_NO_THROW(runClusterlab(o));
    std::ifstream a(fs::path(o.out) / "run.json");
    const auto    ra = nlohmann::json::parse(a);
    EXPECT_EQ(ra["settings"]["packets"], width);
    for(size_t m = 0; m < ra["methods"].size(); ++m)
    {
      EXPECT_EQ(ra["methods"][m]["hit_agreement"].get<double>(), 1.0);
      EXPECT_EQ(ra["methods"][m]["mean_ao_two_level"], rb["methods"][m]["mean_ao_two_level"]) << width;
      EXPECT_EQ(ra["methods"][m]["mean_ao_flat"], rb["methods"][m]["mean_ao_flat"]) << width;
    }
  }
}

TEST(Structures, HitsAgreeOnSharedScenes)
{
  int ran = 0;
  for(const std::string name : {"bunny", "torcs_forza", "kicad_samtec_fmc"})
  {
    const std::string path = sharedScenePath(name);
    if(path.empty())
      continue;
    ++ran;
    SCOPED_TRACE(name);
    RunOptions o;
    o.scene   = path;
    o.methods = {"clusterlib", "morton"};
    o.trace   = smallTrace(128);
    o.images  = false;
    o.out     = scratch("agree_" + name).string();
    ASSERT_NO_THROW(runClusterlab(o));
  }
  if(ran == 0)
    GTEST_SKIP() << "no scenes in ../shared/scenes";
}

TEST(Structures, VisitsAreDeterministicAcrossThreadsAndRuns)
{
  const TriangleMesh mesh    = makeFoliage(20000);
  const ClusterItems items   = triangleItems(mesh);
  const Bounds       bounds  = meshBounds(mesh);
  double             seconds = 0;
  const auto         clustering =
      std::make_shared<const Clustering>(makeClustering("clusterlib", mesh, items, ClusterSettings{}, true, seconds));
  const Camera          camera = automaticViews(bounds, 1)[0];
  std::vector<uint32_t> reference;
  for(int threads : {1, 2, 1, 2})
  {
    EmbreeDevice        device(threads);
    ClusteredStructures structures(device, mesh, clustering, threads > 1);
    TraceSettings       s   = smallTrace(80);
    s.threads               = threads;
    const VisitView       v = countVisits(structures, camera, 0, bounds, s);
    std::vector<uint32_t> all(v.primaryVisits);
    all.insert(all.end(), v.aoVisits.begin(), v.aoVisits.end());
    if(reference.empty())
      reference = all;
    else
      EXPECT_EQ(all, reference) << threads << " threads";
  }
  uint64_t total = 0;
  for(uint32_t x : reference)
    total += x;
  EXPECT_GT(total, 0u);
}

TEST(Structures, KnownVisitCounts)
{
  // Two clusters (one per quad). A camera at (0.5, 0.5, 2) looking down -z
  // with a narrow field of view sees only quad A: every primary ray hits it
  // after entering exactly one cluster box, B's box is never entered.
  const TriangleMesh mesh = twoQuads();
  const auto   clustering = std::make_shared<const Clustering>(Clustering{"test", {{0, 2}, {2, 2}}, {0, 1, 2, 3}});
  EmbreeDevice device(1);
  ClusteredStructures structures(device, mesh, clustering, false);
  Camera              camera;
  camera.position   = {0.5f, 0.5f, 2.0f};
  camera.target     = {0.5f, 0.5f, 1.0f};
  camera.yfov       = 0.2f;
  TraceSettings s   = smallTrace(32);
  s.aoSamples       = 0;
  const VisitView v = countVisits(structures, camera, 0, meshBounds(mesh), s);
  for(size_t p = 0; p < v.primaryVisits.size(); ++p)
  {
    ASSERT_NE(v.primary.hits[p].triangle, kNoHit);
    EXPECT_LT(v.primary.hits[p].triangle, 2u);
    EXPECT_EQ(v.primaryVisits[p], 1u);
  }
  // A ray that misses everything visits no cluster.
  const float origin[3]{50, 50, 2}, away[3]{0, 0, 1};
  uint32_t    visits = 7;
  const Hit   miss   = intersect(structures.countingTarget(), origin, away, 1e30f, &visits);
  EXPECT_EQ(miss.triangle, kNoHit);
  EXPECT_EQ(visits, 0u);
  // And between the quads, straight down: no box contains x = 50.
  const float down[3]{0, 0, -1};
  EXPECT_EQ(intersect(structures.countingTarget(), origin, down, 1e30f, &visits).triangle, kNoHit);
  EXPECT_EQ(visits, 0u);
}
