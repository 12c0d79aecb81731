// clusterlib on the shared real meshes (../shared/scenes/*.glb): the
// properties, determinism and vertex limits that test_clusters.cpp and
// test_connectivity.cpp check on generated inputs. A separate target, since
// loading glTF needs the harness's scene loader; each test skips when the
// scenes are absent.
#include "scene_meshes.hpp"
#include "tie_order.hpp"

#include <cstdio>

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

// q3_oacmpctf3 stores most of its triangles twice (125,465 of 168,273 share
// their centroid with another). Under a 64-vertex limit the order of those
// twins decides where cuts fall between them, and with it the clustering: in
// index order 3201 clusters (SA ratio 3.741), with every group of twins
// reversed 3209 (3.573); nv_cluster_builder, whose std::sort leaves twins in
// an unspecified order, gives 3207 (3.615) and 3212 (3.738) on the same two
// inputs. Any renumbering that keeps the twins' order gives the same clusters.
TEST(TieOrder, DecidesTheVertexLimitedClusteringOfQ3)
{
  Mesh mesh;
  if(!loadSharedScene("q3_oacmpctf3", mesh))
    GTEST_SKIP() << "q3_oacmpctf3 not in ../shared/scenes: the tie-order effect not checked";
  nvcluster_Config config      = makeConfig(32, 128);
  config.maxClusterVertices    = 64;
  config.costUnderfillVertices = 0.5f;
  EXPECT_GT(tiedTriangleCount(mesh), mesh.triangles.size() / 2);
  Renumbering identity(mesh.triangles.size());
  for(uint32_t t = 0; t < identity.size(); ++t)
    identity[t] = t;
  const auto clusters = renumberedClusters(mesh, identity, config);
  EXPECT_EQ(renumberedClusters(mesh, shuffleKeepingTies(mesh, 7), config), clusters);
  const auto reversed = renumberedClusters(mesh, reverseTies(mesh), config);
  std::printf("q3_oacmpctf3 [32,128] 64 vertices: %zu clusters in index order, %zu with the twins reversed\n",
              clusters.size(), reversed.size());
  EXPECT_NE(reversed.size(), clusters.size());
}
