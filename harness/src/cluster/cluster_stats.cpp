#include "cluster/cluster_stats.hpp"

#include <algorithm>

namespace clusterlab {

double boxHalfArea(const nvcluster_AABB& b)
{
  const double sx = double(b.bboxMax[0]) - b.bboxMin[0], sy = double(b.bboxMax[1]) - b.bboxMin[1],
               sz = double(b.bboxMax[2]) - b.bboxMin[2];
  return sx * (sy + sz) + sy * sz;
}

void growBox(nvcluster_AABB& into, const nvcluster_AABB& b)
{
  for(int k = 0; k < 3; ++k)
  {
    into.bboxMin[k] = std::min(into.bboxMin[k], b.bboxMin[k]);
    into.bboxMax[k] = std::max(into.bboxMax[k], b.bboxMax[k]);
  }
}

uint32_t uniqueVertexCount(std::span<const uint32_t> indices, const nvcluster_Range& cluster,
                           std::span<const uint32_t> items, std::vector<uint32_t>& scratch)
{
  scratch.clear();
  for(uint32_t k = cluster.offset; k < cluster.offset + cluster.count; ++k)
    for(uint32_t j = 0; j < 3; ++j)
      scratch.push_back(indices[size_t(items[k]) * 3 + j]);
  std::sort(scratch.begin(), scratch.end());
  return uint32_t(std::unique(scratch.begin(), scratch.end()) - scratch.begin());
}

ClusterStats clusterStats(std::span<const nvcluster_AABB> boxes, std::span<const nvcluster_Range> clusters,
                          std::span<const uint32_t> items, uint32_t maxClusterSize)
{
  ClusterStats   stats;
  nvcluster_AABB root{};
  double         clusterArea = 0.0;
  size_t         clustered   = 0;
  for(const nvcluster_Range& r : clusters)
  {
    nvcluster_AABB b{};
    for(uint32_t k = r.offset; k < r.offset + r.count; ++k)
      growBox(b, boxes[items[k]]);
    growBox(root, b);
    clusterArea += boxHalfArea(b);
    clustered += r.count;
  }
  stats.clusterCount = uint32_t(clusters.size());
  stats.fill         = clusters.empty() ? 0.0 : double(clustered) / (double(clusters.size()) * maxClusterSize);
  stats.saRatio      = clusters.empty() ? 0.0 : clusterArea / boxHalfArea(root);
  return stats;
}

}  // namespace clusterlab
