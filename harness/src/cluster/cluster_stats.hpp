// Quality of a clustering, reported beside its time.
#pragma once

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>
#include <vector>

namespace clusterlab {

struct ClusterStats
{
  uint32_t clusterCount = 0;
  double   fill         = 0.0;  // items / (clusters * maxClusterSize)
  double   saRatio      = 0.0;  // sum of cluster box half areas / the root box's
};

// Half the surface area (in double), and growing a box by another.
double boxHalfArea(const nvcluster_AABB& b);
void   growBox(nvcluster_AABB& into, const nvcluster_AABB& b);

// The distinct vertices of one cluster: `indices` holds 3 per triangle, the
// cluster is triangles items[cluster.offset ...][cluster.count]. `scratch` is
// reused storage, so a loop over clusters allocates once.
uint32_t uniqueVertexCount(std::span<const uint32_t> indices, const nvcluster_Range& cluster,
                           std::span<const uint32_t> items, std::vector<uint32_t>& scratch);

ClusterStats clusterStats(std::span<const nvcluster_AABB> boxes, std::span<const nvcluster_Range> clusters,
                          std::span<const uint32_t> items, uint32_t maxClusterSize);

}  // namespace clusterlab
