// Shared helpers of the clusterlib tests: a scoped context, generated inputs,
// the shared real meshes, and the invariant checks every property test runs.
#pragma once

#include "mesh.hpp"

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

using clusterlab::Tri;
using clusterlab::Vec3;

struct Mesh : clusterlab::TriangleMesh
{
  Items items() const;  // one box per triangle
};

nvcluster_AABB box(Vec3 lo, Vec3 hi);

Items randomBoxes(uint32_t count, uint32_t seed, float maxSize);
Items duplicateCentroids(uint32_t count, uint32_t distinct, uint32_t seed);
Items zeroSizeBoxes(uint32_t count, uint32_t seed);
Mesh  gridMesh(uint32_t cellsX, uint32_t cellsY);
Mesh  icosphere(uint32_t subdivisions);

// ../shared/scenes/NAME.glb, or empty when absent (callers then skip).
std::string              sharedScenePath(const std::string& name);
bool                     loadSharedScene(const std::string& name, Mesh& mesh);
std::vector<std::string> sharedSceneNames();

// Checks the guarantees of a successful build of `segments` (or of all items
// as one segment when empty): items a permutation, clusters contiguous and
// tiling their segment in ascending offset, sizes in [min, max] but for one
// undersized cluster per segment, count within the bound, items ascending in x
// within each cluster.
void expectValidClustering(const Items& items, const nvcluster_Config& config,
                           const std::vector<nvcluster_Range>& clusterRanges, const std::vector<uint32_t>& clusterItems,
                           const std::vector<nvcluster_Range>& segments        = {},
                           const std::vector<nvcluster_Range>& segmentClusters = {});

nvcluster::ClusterStorage cluster(const Items& items, const nvcluster_Config& config, bool parallel = true);

nvcluster_Config makeConfig(uint32_t minSize, uint32_t maxSize, float costUnderfill = 0.1f, float costOverlap = 0.1f,
                            uint32_t preSplit = 0);

}  // namespace test
