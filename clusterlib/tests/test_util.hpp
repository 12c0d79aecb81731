// Shared helpers of the clusterlib tests: a scoped context, generated inputs,
// and the invariant checks the property tests run. Needs only clusterlib,
// GoogleTest and TBB; the glTF scenes are in shared_scenes.hpp.
#pragma once

#include <nvcluster/nvcluster.h>
#include <nvcluster/nvcluster_storage.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace test {

struct ScopedContext
{
  nvcluster_Context context = nullptr;
  explicit ScopedContext(bool parallelize = true)
  {
    nvcluster_ContextCreateInfo info{};
    info.parallelize = parallelize ? NVCLUSTER_TRUE : NVCLUSTER_FALSE;
    EXPECT_EQ(nvclusterCreateContext(&info, &context), NVCLUSTER_SUCCESS);
  }
  ~ScopedContext() { nvclusterDestroyContext(context); }
  ScopedContext(const ScopedContext&)            = delete;
  ScopedContext& operator=(const ScopedContext&) = delete;
};

// Boxes and centroids (box centres) of items to cluster.
struct Items
{
  std::vector<nvcluster_AABB>  boxes;
  std::vector<nvcluster_Vec3f> centroids;

  void add(const nvcluster_AABB& box)
  {
    boxes.push_back(box);
    centroids.push_back({(box.bboxMin[0] + box.bboxMax[0]) * 0.5f, (box.bboxMin[1] + box.bboxMax[1]) * 0.5f,
                         (box.bboxMin[2] + box.bboxMax[2]) * 0.5f});
  }
  uint32_t        size() const { return uint32_t(boxes.size()); }
  nvcluster_Input input() const
  {
    nvcluster_Input in{};
    in.itemBoundingBoxes = boxes.data();
    in.itemCentroids     = centroids.data();
    in.itemCount         = size();
    return in;
  }
};

using Vec3 = std::array<float, 3>;
using Tri  = std::array<uint32_t, 3>;

// A triangle mesh: positions and triangle indices.
struct Mesh
{
  std::vector<Vec3> positions;
  std::vector<Tri>  triangles;

  Items items() const;  // one box per triangle, its centre as the centroid
};

nvcluster_AABB box(Vec3 lo, Vec3 hi);

// Generated inputs, deterministic for a seed.
Items randomBoxes(uint32_t count, uint32_t seed, float maxSize);
Items duplicateCentroids(uint32_t count, uint32_t distinct, uint32_t seed);
Items zeroSizeBoxes(uint32_t count, uint32_t seed);
Mesh  gridMesh(uint32_t cellsX, uint32_t cellsY);  // two triangles per cell, in the z = 0 plane
Mesh  icosphere(uint32_t subdivisions);            // a unit sphere of 20 * 4^subdivisions triangles

// The mesh's index buffer, three indices a triangle.
std::vector<uint32_t> flatIndices(const Mesh& mesh);

// A mesh's triangle items with its index buffer as itemVertices.
struct MeshInput
{
  Items                 items;
  std::vector<uint32_t> vertices;
  nvcluster_Input       input;

  explicit MeshInput(const Mesh& mesh);
  MeshInput(const MeshInput&)            = delete;  // input points into the members
  MeshInput& operator=(const MeshInput&) = delete;
};

// Checks the guarantees of a successful build of `segments` (or of all items
// as one segment when empty): items a permutation, clusters contiguous and
// tiling their segment in ascending offset, sizes in [min, max] but for one
// undersized cluster per segment, count within the bound, items ascending in x
// within each cluster.
void expectValidClustering(const Items& items, const nvcluster_Config& config,
                           const std::vector<nvcluster_Range>& clusterRanges, const std::vector<uint32_t>& clusterItems,
                           const std::vector<nvcluster_Range>& segments        = {},
                           const std::vector<nvcluster_Range>& segmentClusters = {});

// A build that must succeed.
nvcluster::ClusterStorage cluster(const Items& items, const nvcluster_Config& config, bool parallel = true);
nvcluster::ClusterStorage cluster(const nvcluster_Input& input, const nvcluster_Config& config, bool parallel = true);

nvcluster_Config makeConfig(uint32_t minSize, uint32_t maxSize, float costUnderfill = 0.1f, float costOverlap = 0.1f,
                            uint32_t preSplit = 0);
// [1, maxSize] with a vertex limit.
nvcluster_Config limitConfig(uint32_t maxSize, uint32_t maxVertices, float costUnderfillVertices = 0.0f);

// Unique vertices of each cluster, counted from the index buffer.
std::vector<uint32_t> clusterVertexCounts(const nvcluster::ClusterStorage& s, const std::vector<uint32_t>& indices,
                                          uint32_t verticesPerItem);

// The same items array and cluster ranges, byte for byte.
bool sameClusters(const nvcluster::ClusterStorage& a, const nvcluster::ClusterStorage& b);
// A sequential build equals parallel builds on 1, 2, 3 and 8 threads, and a
// repeated sequential one.
void expectDeterministic(const Items& items, const nvcluster_Config& config);
// Builds with sizes 64, 128, 256 and vertex limits 64 to 256 give a tiling
// permutation within both limits.
void expectVertexLimitsHold(const Mesh& mesh, const std::string& name);

}  // namespace test
