// Packets of every width trace what single rays trace, and a run replayed
// from its run.json (or given its recorded cameras) measures the same.
#include "cluster/knobs.hpp"
#include "cluster/methods.hpp"
#include "measure/run_arguments.hpp"
#include "measure/stages.hpp"
#include "report/replay.hpp"
#include "test_support.hpp"
#include "trace/ray_queries.hpp"
#include "trace/views.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json readRun(const std::string& folder)
{
  std::ifstream in(fs::path(folder) / "run.json");
  return json::parse(in);
}

// The fields of a methods entry that do not depend on timing.
const char* const kDeterministic[] = {"method",
                                      "config",
                                      "cluster_count",
                                      "size_histogram",
                                      "fill",
                                      "mean_unique_vertices",
                                      "sa_ratio",
                                      "overlap_ratio",
                                      "sah_cost_ratio",
                                      "visits_per_primary_ray",
                                      "visits_per_ao_ray",
                                      "pierced_per_primary_ray",
                                      "pierced_per_ao_ray",
                                      "hit_agreement",
                                      "hit_ties",
                                      "hit_edge_cracks",
                                      "mean_ao_flat",
                                      "mean_ao_two_level"};

void expectSameDeterministicFields(const json& a, const json& b)
{
  ASSERT_EQ(a["methods"].size(), b["methods"].size());
  for(size_t m = 0; m < a["methods"].size(); ++m)
    for(const char* key : kDeterministic)
      EXPECT_EQ(a["methods"][m].value(key, json()), b["methods"][m].value(key, json()))
          << a["methods"][m]["method"] << " " << key;
}

// Every view of `scene` traced through the flat and a two-level structure
// at every packet width agrees with single rays, hit for hit, and gives the
// same AO.
void expectPacketsAgree(const TriangleMesh& mesh, const std::string& name)
{
  EmbreeDevice        device(0);
  const FlatStructure flat(device, mesh);
  const Bounds        bounds  = meshBounds(mesh);
  const auto          views   = automaticViews(referencedPositions(mesh), 3);
  const ClusterItems  items   = triangleItems(mesh);
  double              seconds = 0;
  const auto          cluster =
      std::make_shared<const Clustering>(makeClustering("morton", mesh, items, ClusterSettings{}, false, seconds));
  const ClusteredStructures two(device, mesh, cluster, false);
  for(const TraceTarget& target : {flat.target(), two.twoLevelTarget()})
    for(uint32_t v = 0; v < views.size(); ++v)
    {
      TraceSettings s      = smallTrace(61);  // not a multiple of 4: partial packets at the edges
      s.aoSamples          = 6;               // nor of the packet width
      const TracedView one = traceView(target, views[v], v, bounds, s);
      for(uint32_t width : {4u, 8u, 16u})
      {
        s.packets             = width;
        const TracedView wide = traceView(target, views[v], v, bounds, s);
        const Agreement  a    = compareHits(one.primary, wide.primary);
        EXPECT_EQ(a.agreeing, a.rays) << name << " view " << v << " packets " << width;
        double aoDifference = 0;
        for(size_t p = 0; p < one.ao.size(); ++p)
          aoDifference += std::fabs(double(one.ao[p]) - double(wide.ao[p]));
        EXPECT_LE(aoDifference / double(one.ao.size()), 1e-3) << name << " view " << v << " packets " << width;
      }
    }
}

}  // namespace

TEST(Packets, EveryWidthAgreesWithSingleRaysOnBuiltinScenes)
{
  for(const BuiltinScene& scene : builtinScenes())
    expectPacketsAgree(scene.make(20000), scene.name);
}

TEST(Packets, EveryWidthAgreesWithSingleRaysOnSharedScenes)
{
  int tried = 0;
  for(const char* name : {"bunny", "kicad_samtec_fmc", "q3_oa_minia"})
  {
    const std::string path = sharedScenePath(name);
    if(path.empty())
      continue;
    expectPacketsAgree(loadScene(path, 0).mesh, name);
    ++tried;
  }
  if(tried == 0)
    GTEST_SKIP() << "none of bunny, kicad_samtec_fmc, q3_oa_minia in ../shared/scenes";
}

TEST(Packets, OtherWidthsAreRefused)
{
  RunOptions o;
  o.trace.packets = 2;
  EXPECT_EQ(runError(o), "--packets must be 1, 4, 8 or 16 (got 2)");
}

TEST(Replay, AReplayedRunMeasuresTheSame)
{
  RunOptions o;
  o.scene               = "city";
  o.triangles           = 30000;
  o.methods             = {"clusterlib", "morton", "meshopt", "flat"};
  o.cluster.maxSize     = 64;
  o.cluster.minSize     = 16;
  o.cluster.underfill   = 0.3f;
  o.cluster.overlap     = 0.7f;
  o.cluster.maxVertices = 96;
  o.cluster.adjacency   = Adjacency::edges;
  o.trace               = smallTrace(80);
  o.trace.packets       = 8;
  o.views               = 2;
  o.up                  = UpAxis::z;
  o.images              = false;
  o.out                 = scratch("replay_original").string();
  ASSERT_NO_THROW(runClusterlab(o));
  const json original = readRun(o.out);

  RunOptions replay = replayOptions((fs::path(o.out) / "run.json").string());
  EXPECT_EQ(replay.scene, "city");
  EXPECT_EQ(replay.triangles, 30000u);
  EXPECT_EQ(replay.methods, o.methods);
  EXPECT_EQ(replay.cluster.underfill, 0.3f);
  EXPECT_EQ(replay.cluster.adjacency, Adjacency::edges);
  EXPECT_EQ(replay.trace.packets, 8u);
  EXPECT_EQ(replay.cameras.size(), 2u);
  EXPECT_EQ(replay.up, UpAxis::z);
  EXPECT_FALSE(replay.images);
  replay.out = scratch("replay_again").string();
  ASSERT_NO_THROW(runClusterlab(replay));
  const json again = readRun(replay.out);
  expectSameDeterministicFields(original, again);
  EXPECT_EQ(original["settings"]["cameras"], again["settings"]["cameras"]);
  EXPECT_EQ(original["scene"], again["scene"]);
}

TEST(Replay, ARecordedCameraGivesTheSameVisits)
{
  RunOptions o;
  o.scene     = "foliage";
  o.triangles = 20000;
  o.methods   = {"clusterlib"};
  o.trace     = smallTrace(64);
  o.views     = 1;
  o.images    = false;
  o.out       = scratch("camera_original").string();
  ASSERT_NO_THROW(runClusterlab(o));
  const json original = readRun(o.out);

  RunOptions given = o;
  given.cameras    = {parseCamera(original["settings"]["cameras"][0]["camera"].get<std::string>())};
  given.out        = scratch("camera_given").string();
  ASSERT_NO_THROW(runClusterlab(given));
  const json again = readRun(given.out);
  EXPECT_EQ(again["settings"]["camera_source"], "command line");
  expectSameDeterministicFields(original, again);
  // And a different camera measures something else: the test can fail.
  Camera moved = given.cameras[0];
  moved.position[1] += 50.0f;
  given.cameras = {moved};
  given.out     = scratch("camera_moved").string();
  ASSERT_NO_THROW(runClusterlab(given));
  EXPECT_NE(readRun(given.out)["methods"][0]["pierced_per_primary_ray"],
            original["methods"][0]["pierced_per_primary_ray"]);
}

TEST(Replay, WhatCannotBeReplayedIsAClearError)
{
  const fs::path dir = scratch("replay_bad");
  fs::create_directories(dir);
  auto refusal = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    try
    {
      replayOptions(path);
      return std::string();
    }
    catch(const std::runtime_error& e)
    {
      return std::string(e.what()).substr(path.size());
    }
  };
  EXPECT_EQ(refusal("missing.json", "").substr(0, 2), ": ");
  EXPECT_EQ(refusal("array.json", "[1, 2]"), ": not a JSON object");
  EXPECT_EQ(refusal("other.json", R"({"tool": "other", "schema_version": 1})"), ": not a clusterlab run.json");
  const std::string old = R"({"tool": "clusterlab", "schema_version": 1,
    "scene": {"name": "city", "source": "built-in", "triangles": 100}, "methods": []})";
  EXPECT_EQ(refusal("old.json", old).substr(0, 42), ": no usable scene.triangle_budget to repla");
}

// Options printed back as `clusterlab run` arguments: every knob and ray
// setting that differs from the defaults appears once with its value, under
// the option name the command line registers (the knob table's).
TEST(RunArguments, EveryChangedOptionOnceWithItsValue)
{
  RunOptions o;
  EXPECT_EQ(runArguments(o), "--scene terrain --min-size 32 --max-size 128 --underfill 0.1 --overlap 0.1");
  o.scene                     = "my scene.glb";
  o.cluster.presplit          = 4096;
  o.cluster.maxVertices       = 64;
  o.cluster.underfillVertices = 0.015f;
  o.cluster.adjacency         = Adjacency::edges;
  o.methods                   = {"clusterlib", "meshopt"};
  o.trace.width               = 320;
  o.trace.aoDistance          = 0.3f;
  o.trace.packets             = 8;
  o.embreeConfig              = "isa=sse4.2";
  o.up                        = UpAxis::x;
  const std::string text      = runArguments(o);
  for(const char* expected :
      {"--scene 'my scene.glb' ", " --presplit 4096", " --max-vertices 64", " --underfill-vertices 0.015",
       " --adjacency edges", " --method clusterlib,meshopt", " --width 320", " --ao-distance 0.3", " --packets 8",
       " --embree-config isa=sse4.2", " --up x"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " in " << text;
  for(const KnobName& k : knobNames())
  {
    const size_t at = text.find(std::string(" ") + k.option + " ");
    EXPECT_EQ(text.find(std::string(" ") + k.option + " ", at + 1), std::string::npos) << k.option << " twice";
  }
  EXPECT_EQ(text.find("--height"), std::string::npos);     // unchanged
  EXPECT_EQ(text.find("--triangles"), std::string::npos);  // not given
}

// The method table reads its own configs back: clusterlib's holds every
// knob; a size baseline's only the size; meshopt's (the sizes it used) only
// when nothing else recorded the settings; a config short of a knob is refused.
TEST(RunArguments, SettingsComeBackFromTheConfigs)
{
  ClusterSettings s;
  s.minSize = 16, s.maxSize = 64, s.underfill = 0.25f, s.overlap = 1.75f, s.maxVertices = 96;
  s.adjacency                        = Adjacency::vertices;
  const ClusteringMethod* clusterlib = findMethod("clusterlib");
  const ClusteringMethod* morton     = findMethod("morton");
  const ClusteringMethod* meshopt    = findMethod("meshopt");
  const ClusterSettings   fromAll    = settingsFromConfigs(
           {meshopt, morton, clusterlib}, {meshopt->config(s), morton->config(s), clusterlib->config(s)}, {});
  EXPECT_EQ(clusterlib->config(fromAll).size(), clusterlib->config(s).size());
  for(size_t k = 0; k < clusterlib->config(s).size(); ++k)
    EXPECT_TRUE(clusterlib->config(fromAll)[k].value == clusterlib->config(s)[k].value) << clusterlib->config(s)[k].key;
  const ClusterSettings fromMorton =
      settingsFromConfigs({meshopt, morton}, {meshopt->config(s), morton->config(s)}, {});
  EXPECT_EQ(fromMorton.maxSize, 64u);
  EXPECT_EQ(fromMorton.maxVertices, 0u);  // morton records none, and meshopt's are what it used
  EXPECT_EQ(settingsFromConfigs({meshopt}, {meshopt->config(s)}, {}).maxVertices, 96u);
  std::vector<ConfigValue> short_ = clusterlib->config(s);
  short_.erase(short_.begin() + 1);
  EXPECT_THROW(settingsFromConfigs({clusterlib}, {short_}, {}), std::runtime_error);
  ClusterSettings t;
  EXPECT_THROW(setKnob(t, {"max_size", std::string("big")}), std::runtime_error);
  EXPECT_THROW(setKnob(t, {"no_such_knob", 1u}), std::runtime_error);
  EXPECT_THROW(setKnob(t, {"adjacency", std::string("diagonal")}), std::runtime_error);
}
