// A run end to end through runClusterlab, and its clear errors.
#include "cluster/methods.hpp"
#include "measure/stages.hpp"
#include "report/images.hpp"
#include "test_support.hpp"
#include "trace/ray_queries.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <stdexcept>

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;

TEST(EndToEnd, RunWritesEveryDocumentedField)
{
  RunOptions o;
  o.scene          = "spheres";
  o.triangles      = 20000;
  o.methods        = {"clusterlib", "morton", "flat"};
  o.trace          = smallTrace(120);
  o.out            = scratch("end_to_end").string();
  o.exportClusters = scratch("end_to_end_clu").string();
  ASSERT_NO_THROW(runClusterlab(o));
  std::ifstream in(fs::path(o.out) / "run.json");
  const auto    run = nlohmann::json::parse(in);
  for(const char* key : {"schema_version", "scene", "environment", "command_line", "methods", "settings", "flat"})
    EXPECT_TRUE(run.contains(key)) << key;
  for(const char* key : {"name", "triangles", "bounds"})
    EXPECT_TRUE(run["scene"].contains(key)) << key;
  for(const char* key : {"cpu", "threads", "embree_version", "embree_isa", "embree_kernel", "compiler", "git_commit"})
    EXPECT_TRUE(run["environment"].contains(key)) << key;
  EXPECT_NE(run["environment"]["embree_isa"], "unknown");
  EXPECT_NE(run["environment"]["embree_kernel"], "unknown");
  EXPECT_EQ(run["settings"]["embree_config"], "");
  ASSERT_EQ(run["methods"].size(), 3u);
  for(const auto& m : run["methods"])
    for(const char* key : {"method", "config", "cluster_count", "fill", "sa_ratio", "overlap_ratio", "sah_cost_ratio",
                           "visits_per_primary_ray", "visits_per_ao_ray", "pierced_per_primary_ray",
                           "pierced_per_ao_ray", "primary_mrays_flat", "primary_mrays_two_level", "ao_mrays_flat",
                           "ao_mrays_two_level", "hit_agreement", "build"})
      EXPECT_TRUE(m.contains(key)) << m["method"] << " " << key;
  EXPECT_GT(run["methods"][0]["cluster_count"].get<int>(), 0);
  EXPECT_GT(run["methods"][0]["visits_per_primary_ray"].get<double>(), 0.0);
  EXPECT_GT(run["methods"][0]["pierced_per_primary_ray"].get<double>(), 0.0);
  EXPECT_EQ(run["images"]["clusterlib"]["pierced"], "clusterlib_pierced.png");
  EXPECT_TRUE(fs::exists(fs::path(o.out) / "clusterlib_pierced.exr"));
  for(const char* image : {"ao.png", "clusterlib_clusters.png", "clusterlib_visits.png", "clusterlib_pierced.png",
                           "clusterlib_time.png", "comparison.png"})
  {
    uint32_t w = 0, h = 0;
    bool     varies = false;
    ASSERT_TRUE(readImageInfo((fs::path(o.out) / image).string(), w, h, varies)) << image;
    EXPECT_TRUE(varies) << image << " is constant";
    if(std::string(image) != "comparison.png")  // each picture: the trace's size in its title and bar frame
    {
      EXPECT_EQ(w, 120u) << image;
      EXPECT_EQ(h, framedHeight(90u)) << image;
      EXPECT_GT(framedHeight(90u), 90u);
    }
  }
  // One sheet per view, each with six columns of 120-pixel cells after the
  // 240-pixel row labels: clusters, visits and pierced of primary and of AO
  // rays, trace time.
  const std::vector<std::string> sheets{"comparison.png", "comparison-view2.png", "comparison-view3.png"};
  EXPECT_EQ(run["images"]["comparisons"], sheets);
  EXPECT_EQ(run["images"]["comparison"], "comparison.png");
  for(const std::string& sheet : sheets)
  {
    uint32_t w = 0, h = 0;
    bool     varies = false;
    ASSERT_TRUE(readImageInfo((fs::path(o.out) / sheet).string(), w, h, varies)) << sheet;
    EXPECT_TRUE(varies) << sheet;
    EXPECT_EQ(w, 240u + 6u * (120u + 6u)) << sheet;
  }
  EXPECT_TRUE(fs::exists(fs::path(o.exportClusters) / "clusterlib.clu"));
  // The exported clustering evaluates again through --clusters, with the same
  // cluster count.
  RunOptions again     = o;
  again.clustersFile   = (fs::path(o.exportClusters) / "clusterlib.clu").string();
  again.exportClusters = "";
  again.images         = false;
  again.out            = scratch("end_to_end_again").string();
  ASSERT_NO_THROW(runClusterlab(again));
  std::ifstream in2(fs::path(again.out) / "run.json");
  const auto    run2 = nlohmann::json::parse(in2);
  EXPECT_EQ(run2["methods"][0]["cluster_count"], run["methods"][0]["cluster_count"]);
  EXPECT_EQ(run2["methods"][0]["visits_per_primary_ray"], run["methods"][0]["visits_per_primary_ray"]);
}

TEST(EndToEnd, BadSceneIsAClearError)
{
  RunOptions o;
  o.scene = "no-such-scene";
  o.out   = scratch("bad").string();
  try
  {
    runClusterlab(o);
    FAIL() << "expected an error";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("no-such-scene"), std::string::npos);
  }
}

TEST(EndToEnd, BadOptionsAreClearErrorsInALibraryCall)
{
  // Library callers get the checks the command line gets, before any work.
  RunOptions good;
  good.scene     = "city";
  good.triangles = 2000;
  good.trace     = smallTrace(32);
  good.images    = false;
  good.out       = scratch("bad_options").string();
  struct Case
  {
    const char* expected;
    void (*change)(RunOptions&);
  };
  const Case cases[] = {
      {"--width must be 1 to 16384 (got 0)", [](RunOptions& o) { o.trace.width = 0; }},
      {"--height must be 1 to 16384 (got 0)", [](RunOptions& o) { o.trace.height = 0; }},
      {"--width must be 1 to 16384 (got 16385)", [](RunOptions& o) { o.trace.width = 16385; }},
      {"unknown method 'fast' (clusterlib, index, morton, random, meshopt, flat)",
       [](RunOptions& o) {
         o.methods = {"morton", "fast"};
       }},
      {"unknown method 'file'", [](RunOptions& o) { o.methods = {"file"}; }},
      {"--method lists no method", [](RunOptions& o) { o.methods.clear(); }},
      {"--clusters: no file named", [](RunOptions& o) { o.clustersFile = "no-such-file.clu"; }},
      {"--max-size must be at least 1 (got 0)", [](RunOptions& o) { o.cluster.maxSize = 0; }},
      {"--min-size must be at least 1 (got 0)", [](RunOptions& o) { o.cluster.minSize = 0; }},
      {"--min-size must not exceed --max-size", [](RunOptions& o) { o.cluster.minSize = 200; }},
      {"--max-vertices must be 0", [](RunOptions& o) { o.cluster.maxVertices = 2; }},
      {"--underfill must be 0 to 1000 (got -1)", [](RunOptions& o) { o.cluster.underfill = -1.0f; }},
      {"--overlap must be 0 to 1000 (got nan)", [](RunOptions& o) { o.cluster.overlap = std::nanf(""); }},
      {"--underfill-vertices must be 0 to 1000 (got inf)",
       [](RunOptions& o) { o.cluster.underfillVertices = INFINITY; }},
      {"--views must be 1 to 3 (got 0)", [](RunOptions& o) { o.views = 0; }},
      {"--views must be 1 to 3 (got 4)", [](RunOptions& o) { o.views = 4; }},
      {"--triangles must be 2 to 100000000 (got 1)", [](RunOptions& o) { o.triangles = 1; }},
      {"--ao-samples must be 0 to 1024 (got 1025)", [](RunOptions& o) { o.trace.aoSamples = 1025; }},
      {"--ao-distance must be 0 to 10 (got nan)", [](RunOptions& o) { o.trace.aoDistance = std::nanf(""); }},
      {"--threads must be 0 to 1024 (got -1)", [](RunOptions& o) { o.trace.threads = -1; }},
      {"--embree-config may not set threads (use --threads)",
       [](RunOptions& o) { o.embreeConfig = "isa=avx2,threads=4"; }},
      {"--embree-config: 'avx2' is not KEY=VALUE", [](RunOptions& o) { o.embreeConfig = "verbose=0 avx2"; }},
      {"--embree-config: '=1' is not KEY=VALUE", [](RunOptions& o) { o.embreeConfig = "=1"; }},
  };
  for(const Case& c : cases)
  {
    RunOptions o = good;
    c.change(o);
    const std::string error = runError(o);
    EXPECT_EQ(error.rfind(c.expected, 0), 0u) << c.expected << " / got: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_EQ(runError(good), "");
}

TEST(Stages, OneFlatReferenceServesManyMethods)
{
  // What a sweep does: the scene and flat once, then several methods and
  // configs against them; each gives the figures a whole run gives.
  RunOptions o;
  o.scene     = "foliage";
  o.triangles = 20000;
  o.trace     = smallTrace(64);
  o.views     = 2;
  o.images    = false;
  o.methods   = {"clusterlib", "morton"};
  o.out       = scratch("stages_run").string();
  runClusterlab(o);
  std::ifstream in(fs::path(o.out) / "run.json");
  const auto    run = nlohmann::json::parse(in);

  const std::vector<const ClusteringMethod*> methods = validateOptions(o).methods;
  const ThreadLimit                          limit(o.trace.threads);
  const PreparedScene                        scene = prepareScene(o);
  EmbreeDevice                               device(o.trace.threads);
  const FlatReference                        flat = measureFlat(device, scene, o.trace, false);
  ASSERT_EQ(flat.views.size(), 2u);
  for(size_t m = 0; m < methods.size(); ++m)
  {
    const MethodResult r = measureMethod(device, scene, flat, *methods[m], o);
    ASSERT_TRUE(r.clusters);
    const auto& expected = run["methods"][m];
    EXPECT_EQ(r.method, expected["method"]);
    EXPECT_EQ(r.clusters->metrics.basic.clusterCount, expected["cluster_count"]);
    EXPECT_EQ(r.clusters->visitsPerPrimaryRay, expected["visits_per_primary_ray"].get<double>());
    EXPECT_EQ(r.clusters->visitsPerAoRay, expected["visits_per_ao_ray"].get<double>());
    EXPECT_EQ(r.clusters->piercedPerPrimaryRay, expected["pierced_per_primary_ray"].get<double>());
    EXPECT_EQ(r.clusters->piercedPerAoRay, expected["pierced_per_ao_ray"].get<double>());
    EXPECT_EQ(r.clusters->agreement.fraction(), 1.0);
    EXPECT_FALSE(r.pictures);
  }
  // Another config against the same reference: smaller clusters, more of them.
  RunOptions small      = o;
  small.cluster.minSize = 16, small.cluster.maxSize = 32;
  const MethodResult r = measureMethod(device, scene, flat, *findMethod("clusterlib"), small);
  EXPECT_GT(r.clusters->metrics.basic.clusterCount, run["methods"][0]["cluster_count"].get<uint32_t>());
  // Flat measured against itself: no clusters, its own throughput.
  const MethodResult f = measureMethod(device, scene, flat, *findMethod("flat"), o);
  EXPECT_FALSE(f.clusters);
  EXPECT_EQ(f.twoLevel.primaryRays, flat.figures.totals.primaryRays);
}
