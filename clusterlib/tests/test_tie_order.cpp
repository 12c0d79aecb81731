// Where clusterlib and nv_cluster_builder may legitimately differ: the order of
// items with equal centroids. clusterlib's sorts break centroid ties by item
// index (in all three lists); the reference's std::sort leaves them in an
// unspecified order. Renumbering the triangles changes nothing else: the same
// clusters of the same triangles come out, unless the order within a group of
// equal centroids changes.
#include "tie_order.hpp"

using namespace test;

namespace {

// A grid in which every triangle has a twin with the same corners (its own
// vertices, the winding reversed), as double-sided geometry is often stored:
// every centroid is shared by two triangles.
Mesh gridWithTwins(uint32_t cells)
{
  Mesh           mesh  = gridMesh(cells, cells);
  const uint32_t count = uint32_t(mesh.triangles.size()), offset = uint32_t(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), mesh.positions.begin(), mesh.positions.end());
  for(uint32_t t = 0; t < count; ++t)
  {
    const Tri& tri = mesh.triangles[t];
    mesh.triangles.push_back({tri[0] + offset, tri[2] + offset, tri[1] + offset});
  }
  return mesh;
}

nvcluster_Config vertexLimited()
{
  nvcluster_Config config      = makeConfig(32, 128);
  config.maxClusterVertices    = 64;
  config.costUnderfillVertices = 0.5f;
  return config;
}

}  // namespace

TEST(TieOrder, OnlyTheOrderOfEqualCentroidsMatters)
{
  const Mesh mesh = gridWithTwins(50);
  ASSERT_EQ(tiedTriangleCount(mesh), mesh.triangles.size());
  Renumbering identity(mesh.triangles.size());
  for(uint32_t t = 0; t < identity.size(); ++t)
    identity[t] = t;
  for(const nvcluster_Config& config : {makeConfig(32, 128), vertexLimited()})
  {
    const auto clusters = renumberedClusters(mesh, identity, config);
    for(uint32_t seed : {1u, 2u})
      EXPECT_EQ(renumberedClusters(mesh, shuffleKeepingTies(mesh, seed), config), clusters) << "seed " << seed;
    EXPECT_NE(renumberedClusters(mesh, reverseTies(mesh), config), clusters);
  }
}
