// Recursive axis-aligned bisection of items into clusters (nv_cluster_builder's
// algorithm): presort centroids per axis, sweep every split position on all
// three axes, cut at the cheapest admissible one, keep all three lists sorted by
// stable partitioning, stop at maxClusterSize.
//
// Connectivity (connectivity.hpp) adds the ratio cut of weighted connections
// and vertex limits. Inputs are validated by the C boundary (api.cpp); nothing
// here re-checks them.
#pragma once

#include "connectivity.hpp"

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>
#include <vector>

namespace nvcluster {

struct BisectionConfig
{
  uint32_t minClusterSize        = 1;  // ignored under a vertex limit
  uint32_t maxClusterSize        = ~0u;
  float    costUnderfill         = 0.1f;
  float    costOverlap           = 0.1f;
  uint32_t preSplitThreshold     = 0;
  uint32_t maxClusterVertices    = 0;  // 0: no vertex limit (needs vertex bits)
  float    costUnderfillVertices = 0.0f;
  uint32_t itemVertexCount       = 3;

  bool hasVertexLimit() const { return maxClusterVertices != 0; }
};

struct BisectionInput
{
  std::span<const nvcluster_AABB>  boxes;
  std::span<const nvcluster_Vec3f> centroids;
  Connections                      connections;  // optional
};

struct Clustering
{
  // Clusters grouped by segment in input segment order, ascending offset
  // within each segment (tree order).
  std::vector<nvcluster_Range> clusterItemRanges;
  // Per input segment: its range in clusterItemRanges.
  std::vector<nvcluster_Range> segmentClusterRanges;
};

// Writes the item permutation to `items` (all input items; items outside every
// segment keep their place) and returns the clusters. Segments must be valid:
// inside [0, items.size()), not overlapping.
[[nodiscard]] nvcluster_Result buildClusters(bool parallel, const BisectionConfig& config, const BisectionInput& input,
                                             std::span<const nvcluster_Range> segments, std::span<uint32_t> items,
                                             Clustering& clustering);

}  // namespace nvcluster
