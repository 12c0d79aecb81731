// The per-cluster table of a run (METHOD_clusters.csv, doc/results-schema.md):
// each cluster's shape and how many rays pierce and visit it, so that the
// expensive clusters of a clustering can be found, not only its means.
#pragma once

#include "cluster/clustering.hpp"
#include "scene/mesh.hpp"

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace clusterlab {

struct ClusterRow
{
  uint32_t       triangles = 0;
  uint32_t       vertices  = 0;  // distinct mesh vertices of its triangles
  nvcluster_AABB box{};          // the union of its triangles' boxes
  double         surfaceArea = 0.0;
  // Summed over every view's rays (trace/tracing.hpp, ClusterRayCounts).
  uint64_t primaryPierced = 0, aoPierced = 0, primaryVisits = 0, aoVisits = 0;
};

// One row per cluster, in the clustering's order, with the ray counts zero.
std::vector<ClusterRow> clusterShapes(const TriangleMesh& mesh, const ClusterItems& items,
                                      const Clustering& clustering);

// The table as CSV, a header and one line per cluster: cluster (its index in
// the clustering and in a .clu export), triangles, vertices, min_x ... max_z
// (shortest float text, exact), surface_area, primary_pierced, ao_pierced,
// primary_visits, ao_visits.
std::string clusterTableCsv(std::span<const ClusterRow> rows);

}  // namespace clusterlab
