// clusterlib on the shared real meshes (../shared/scenes/*.glb): the
// properties, determinism and vertex limits that test_clusters.cpp and
// test_connectivity.cpp check on generated inputs. A separate target, since
// loading glTF needs the harness's scene loader; each test skips when the
// scenes are absent.
#include "scene_meshes.hpp"

using namespace test;

TEST(Properties, SharedScenes)
{
  int loaded = 0;
  for(const std::string& name : sharedSceneNames())
  {
    Mesh mesh;
    if(name == "fg_terrain_reykjavik" || !loadSharedScene(name, mesh))
      continue;  // the 1.4M-triangle terrain is covered by the benchmark
    ++loaded;
    const Items items = mesh.items();
    for(const nvcluster_Config& config : {makeConfig(32, 128), makeConfig(128, 128, 0, 0),
                                          makeConfig(1, 64, 0.5f, 0.5f), makeConfig(100, 100, 0.1f, 0.1f, 10000)})
    {
      SCOPED_TRACE(name + " [" + std::to_string(config.minClusterSize) + "," + std::to_string(config.maxClusterSize) +
                   "]");
      nvcluster::ClusterStorage result = cluster(items, config);
      expectValidClustering(items, config, result.clusterItemRanges, result.items);
    }
  }
  if(loaded == 0)
    GTEST_SKIP() << "no scenes in ../shared/scenes: real-mesh properties not checked";
}

TEST(Determinism, SharedScenes)
{
  int loaded = 0;
  for(const std::string& name : sharedSceneNames())
  {
    Mesh mesh;
    if(name == "fg_terrain_reykjavik" || !loadSharedScene(name, mesh))
      continue;
    ++loaded;
    SCOPED_TRACE(name);
    expectDeterministic(mesh.items(), makeConfig(32, 128));
  }
  if(loaded == 0)
    GTEST_SKIP() << "no scenes in ../shared/scenes: real-mesh determinism not checked";
}

TEST(VertexLimit, PropertiesOnSharedScenes)
{
  int loaded = 0;
  for(const std::string& name : {std::string("bunny"), std::string("kicad_samtec_fmc"), std::string("torcs_forza")})
  {
    Mesh mesh;
    if(!loadSharedScene(name, mesh))
      continue;
    ++loaded;
    expectVertexLimitsHold(mesh, name);
  }
  if(loaded == 0)
    GTEST_SKIP() << "no scenes in ../shared/scenes: real-mesh vertex limits not checked";
}
