// Renumberings of a mesh's triangles that keep or change the order of
// triangles with equal centroids, the one thing of the input order that
// clusterlib's output depends on (its sorts break centroid ties by item index;
// the reference's std::sort leaves them in an unspecified order).
#pragma once

#include "test_util.hpp"

#include <cstdint>
#include <vector>

namespace test {

// A renumbering: new triangle k is old triangle order[k].
using Renumbering = std::vector<uint32_t>;

// A random renumbering in which every group of equal centroids keeps its order.
Renumbering shuffleKeepingTies(const Mesh& mesh, uint32_t seed);
// The identity, except that each group of equal centroids is reversed.
Renumbering reverseTies(const Mesh& mesh);
// Triangles in groups of equal centroids (of two or more).
uint32_t tiedTriangleCount(const Mesh& mesh);

// The clusters of the renumbered mesh (itemVertices from its index buffer),
// each as the old indices of its triangles, in output order.
std::vector<std::vector<uint32_t>> renumberedClusters(const Mesh& mesh, const Renumbering& order,
                                                      const nvcluster_Config& config);

}  // namespace test
