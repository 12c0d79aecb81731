// The knobs a sweep multiplies, each a list of values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// Each list holds the run's default alone when its option is not given.
struct KnobLists
{
  std::vector<std::string> scenes;
  std::vector<std::string> methods;
  std::vector<uint32_t>    minSize, maxSize, presplit, maxVertices;
  std::vector<float>       underfill, overlap, underfillVertices;
  std::vector<std::string> adjacency;
};

}  // namespace clusterlab
