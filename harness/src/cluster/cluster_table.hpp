// The per-cluster table of a run (METHOD_clusters.csv, doc/results-schema.md):
// each cluster's shape and how many rays pierce and visit it, so that the
// expensive clusters of a clustering can be found, not only its means. It is
// assembled from what a method's measurement computes anyway: the cluster
// boxes (the pierce structure's), the unique vertices (cluster_metrics) and
// the tallies of the exact counts and of Embree's visits (trace/tracing.hpp).
#pragma once

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// Per cluster, summed over every ray of a method's views: the boxes its
// exact counts include (attributed to the box pierced) and the counting
// structure's visits, for primary and AO rays apart. Each vector holds one
// entry per cluster; the sums over clusters are the run's pierced and visit
// totals.
struct ClusterRayCounts
{
  std::vector<uint64_t> primaryPierced, aoPierced, primaryVisits, aoVisits;

  ClusterRayCounts() = default;
  explicit ClusterRayCounts(size_t clusters)
      : primaryPierced(clusters, 0), aoPierced(clusters, 0), primaryVisits(clusters, 0), aoVisits(clusters, 0)
  {
  }
};

// The table's columns, one entry per cluster in the clustering's order.
struct ClusterTable
{
  std::vector<uint32_t>       triangles;
  std::vector<uint32_t>       vertices;  // distinct mesh vertices of its triangles
  std::vector<nvcluster_AABB> boxes;     // the union of its triangles' boxes
  ClusterRayCounts            rays;
};

// The table as CSV, a header and one line per cluster: cluster (its index in
// the clustering and in a .clu export), triangles, vertices, min_x ... max_z
// (shortest float text, exact), surface_area, primary_pierced, ao_pierced,
// primary_visits, ao_visits.
std::string clusterTableCsv(const ClusterTable& table);

}  // namespace clusterlab
