// A run end to end through runClusterlab, and its clear errors.
#include "base/build_features.hpp"
#include "cluster/clu_file.hpp"
#include "cluster/methods.hpp"
#include "compare/compare.hpp"
#include "measure/stages.hpp"
#include "report/images.hpp"
#include "report/replay.hpp"
#include "test_support.hpp"
#include "trace/ray_queries.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <sstream>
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
  for(const char* key :
      {"cpu", "threads", "embree_version", "embree_isa", "embree_kernel", "compiler", "git_commit", "git_dirty"})
    EXPECT_TRUE(run["environment"].contains(key)) << key;
  EXPECT_TRUE(run["environment"]["git_dirty"].is_boolean());
  EXPECT_EQ(run["environment"]["git_commit"].get<std::string>().size(), 40u);  // the full hash of the build
  EXPECT_NE(run["environment"]["embree_isa"], "unknown");
  EXPECT_NE(run["environment"]["embree_kernel"], "unknown");
  EXPECT_EQ(run["settings"]["embree_config"], "");
  ASSERT_EQ(run["methods"].size(), 3u);
  // run.csv: one row per method, scene and method first, the methods' configs among the columns.
  std::ifstream            csv(fs::path(o.out) / "run.csv");
  std::vector<std::string> rows;
  for(std::string line; std::getline(csv, line);)
    rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("scene,method,", 0), 0u) << rows[0];
  EXPECT_NE(rows[0].find(",config.max_size,"), std::string::npos) << rows[0];
  EXPECT_NE(rows[0].find(",pierced_per_ao_ray,"), std::string::npos) << rows[0];
  EXPECT_EQ(rows[1].rfind("spheres,clusterlib,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[3].rfind("spheres,flat,", 0), 0u) << rows[3];
  for(const auto& m : run["methods"])
    for(const char* key : {"method", "config", "cluster_count", "fill", "sa_ratio", "overlap_ratio", "sah_cost_ratio",
                           "visits_per_primary_ray", "visits_per_ao_ray", "pierced_per_primary_ray",
                           "pierced_per_ao_ray", "primary_mrays_flat", "primary_mrays_two_level", "ao_mrays_flat",
                           "ao_mrays_two_level", "hit_agreement", "build"})
      EXPECT_TRUE(m.contains(key)) << m["method"] << " " << key;
  EXPECT_GT(run["methods"][0]["cluster_count"].get<int>(), 0);
  EXPECT_GT(run["methods"][0]["visits_per_primary_ray"].get<double>(), 0.0);
  EXPECT_GT(run["methods"][0]["pierced_per_primary_ray"].get<double>(), 0.0);
  if(kImagesBuilt)  // a build without OpenImageIO writes none (harness.images_not_built)
  {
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
  }
  EXPECT_TRUE(fs::exists(fs::path(o.exportClusters) / "clusterlib.clu"));
  // The exported clustering evaluates again through --clusters, with the same
  // cluster count.
  RunOptions again     = o;
  again.clusterFiles   = {{"file", (fs::path(o.exportClusters) / "clusterlib.clu").string()}};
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
      {"--clusters mine=no-such-file.clu: no file named",
       [](RunOptions& o) {
         o.clusterFiles = {{"mine", "no-such-file.clu"}};
       }},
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

// Two clusterings of one's own and --method morton in one run give three
// methods; a second run of the same files copied elsewhere matches them in
// compare by name and content hash, and a changed file no longer matches.
TEST(NamedClusters, OwnClusteringsAreMethodsThatCompareMatches)
{
  RunOptions exporter;
  exporter.scene          = "foliage";
  exporter.triangles      = 3000;
  exporter.methods        = {"clusterlib", "random", "index"};
  exporter.trace          = smallTrace(48);
  exporter.images         = false;
  exporter.out            = scratch("named_export_run").string();
  exporter.exportClusters = scratch("named_export").string();
  ASSERT_NO_THROW(runClusterlab(exporter));
  const fs::path made = exporter.exportClusters, copies = scratch("named_copies");
  fs::remove_all(copies);
  fs::create_directories(copies);
  fs::copy_file(made / "clusterlib.clu", copies / "a.clu");
  fs::copy_file(made / "random.clu", copies / "b.clu");

  RunOptions o   = exporter;
  o.methods      = {"morton"};
  o.methodsGiven = true;
  o.exportClusters.clear();
  o.clusterFiles = {{"mine", (made / "clusterlib.clu").string()}, {"shuffled", (made / "random.clu").string()}};
  o.out          = scratch("named_first").string();
  ASSERT_NO_THROW(runClusterlab(o));
  const nlohmann::json first = nlohmann::json::parse(std::ifstream(fs::path(o.out) / "run.json"));
  ASSERT_EQ(first["methods"].size(), 3u);
  EXPECT_EQ(first["methods"][0]["method"], "morton");
  EXPECT_EQ(first["methods"][1]["method"], "mine");
  EXPECT_EQ(first["methods"][2]["method"], "shuffled");
  EXPECT_EQ(first["methods"][1]["source"], (made / "clusterlib.clu").string());
  const std::string hash = first["methods"][1]["config"]["clusters_hash"];
  EXPECT_EQ(hash, cluFileHash((made / "clusterlib.clu").string()));
  EXPECT_EQ(hash.rfind("fnv1a64:", 0), 0u);
  EXPECT_NE(first["methods"][2]["config"]["clusters_hash"], hash);
  // The file's clustering measures as the method that made it did.
  const nlohmann::json exported = nlohmann::json::parse(std::ifstream(fs::path(exporter.out) / "run.json"));
  EXPECT_EQ(first["methods"][1]["cluster_count"], exported["methods"][0]["cluster_count"]);
  EXPECT_EQ(first["methods"][1]["pierced_per_primary_ray"], exported["methods"][0]["pierced_per_primary_ray"]);

  // A replay measures the same files under the same names.
  const RunOptions replay = replayOptions((fs::path(o.out) / "run.json").string());
  EXPECT_EQ(replay.methods, std::vector<std::string>{"morton"});
  ASSERT_EQ(replay.clusterFiles.size(), 2u);
  EXPECT_EQ(replay.clusterFiles[1].name, "shuffled");
  EXPECT_EQ(replay.clusterFiles[1].path, (made / "random.clu").string());

  // The same files elsewhere: compare matches all three points.
  o.clusterFiles = {{"mine", (copies / "a.clu").string()}, {"shuffled", (copies / "b.clu").string()}};
  o.out          = scratch("named_second").string();
  ASSERT_NO_THROW(runClusterlab(o));
  auto compared = [&](const std::string& fresh) {
    CompareOptions c;
    c.base  = scratch("named_first").string();
    c.fresh = fresh;
    std::ostringstream out, err;
    runCompare(c, out, err);
    return out.str() + err.str();
  };
  const std::string same = compared(o.out);
  EXPECT_NE(same.find("3 point(s) matched"), std::string::npos) << same;
  // Another clustering under the same name is another point.
  fs::copy_file(made / "index.clu", copies / "b.clu", fs::copy_options::overwrite_existing);
  o.out = scratch("named_third").string();
  ASSERT_NO_THROW(runClusterlab(o));
  const std::string changed = compared(o.out);
  EXPECT_NE(changed.find("2 point(s) matched"), std::string::npos) << changed;
  EXPECT_NE(changed.find("only in NEW: foliage shuffled"), std::string::npos) << changed;
}
