// The knobs a sweep multiplies, each a list of values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// A sweep's --clusters NAME=FILE with the file's content hash
// (cluFileHash), taken when the sweep starts: the grid records it, so a
// changed file makes another grid and a merge needs no file.
struct HashedClusters
{
  std::string name, path, hash;
};

// Each list holds the run's default alone when its option is not given.
struct KnobLists
{
  std::vector<std::string>    scenes;
  std::vector<std::string>    methods;
  std::vector<uint32_t>       minSize, maxSize, presplit, maxVertices;
  std::vector<float>          underfill, overlap, underfillVertices;
  std::vector<std::string>    adjacency;
  std::vector<HashedClusters> clusters;  // one point per scene each, after the methods' points
};

}  // namespace clusterlab
