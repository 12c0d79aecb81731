// Quality of a clustering, reported beside its time.
#pragma once

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>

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

ClusterStats clusterStats(std::span<const nvcluster_AABB> boxes, std::span<const nvcluster_Range> clusters,
                          std::span<const uint32_t> items, uint32_t maxClusterSize);

}  // namespace clusterlab
