// Clustering metrics beyond cluster_stats.hpp: the overlap of cluster boxes,
// unique vertices per cluster, the size histogram, and an SAH cost of the
// two-level structure relative to a flat one from one cost model.
#pragma once

#include "cluster/cluster_stats.hpp"
#include "cluster/clustering.hpp"
#include "scene/mesh.hpp"

#include <cstdint>
#include <vector>

namespace clusterlab {

struct ClusterMetrics
{
  ClusterStats          basic;           // count, fill, surface-area ratio
  std::vector<uint32_t> sizeHistogram;   // sizeHistogram[s] = clusters of s triangles
  std::vector<uint32_t> uniqueVertices;  // per cluster, in the clustering's order
  double                meanUniqueVertices = 0.0;
  uint32_t              maxUniqueVertices  = 0;
  double                overlapRatio       = 0.0;  // sum of pairwise box intersection areas / scene box area
  double                sahCostRatio       = 0.0;  // two-level SAH cost / flat SAH cost
};

// The SAH cost of a binned-SAH BVH over boxes (leaves of at most leafSize),
// in units of root area: sum over nodes of area(node) / area(root), plus
// items x area(leaf) / area(root) per leaf (traversal and intersection cost 1).
double sahCost(const std::vector<nvcluster_AABB>& boxes, uint32_t leafSize, double rootHalfArea);

// The box of each cluster: the union of its triangles' boxes.
std::vector<nvcluster_AABB> clusterBoxes(const ClusterItems& items, const Clustering& clustering);

// The cluster of each of the mesh's triangleCount triangles.
std::vector<uint32_t> clusterOfTriangle(const Clustering& clustering, uint32_t triangleCount);

ClusterMetrics clusterMetrics(const TriangleMesh& mesh, const ClusterItems& items, const Clustering& clustering,
                              uint32_t maxClusterSize, double flatSahCost);

// The flat reference for sahCostRatio: sahCost over the triangle boxes.
double flatSahCost(const ClusterItems& items);

}  // namespace clusterlab
