// A clustering of a mesh's triangles, as every method makes it and every
// consumer (metrics, structures, .clu files) reads it, and the check that
// every clustering passes before it is used.
#pragma once

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// Cluster c is the triangles items[ranges[c].offset ...][ranges[c].count].
struct Clustering
{
  std::string                  method;
  std::vector<nvcluster_Range> ranges;
  std::vector<uint32_t>        items;
};

// Each triangle in exactly one cluster, no empty cluster, and (when
// maxSize != 0) no cluster above maxSize. Throws std::runtime_error.
void validateClustering(const Clustering& clustering, uint32_t triangleCount, uint32_t maxSize);

}  // namespace clusterlab
