// A clustering of a mesh's triangles, as every method makes it and every
// consumer (metrics, structures, .clu files) reads it.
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

}  // namespace clusterlab
