// Item connectivity: the connections the bisection reads (user-given, or made
// from itemVertices), and the per-position costs they add to a split sweep:
// the ratio cut of weighted connections and the vertex underfill under a
// vertex limit (clusterlib-algorithm.md 2.2, 2.3, 2.7).
#pragma once

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>
#include <vector>

namespace nvcluster {

// Connections of every item: item i's are [ranges[i].offset, + count) of the
// target, weight and bit arrays. Weights or bits may be empty. Validated by
// the C boundary: ranges and targets in range, weights finite and >= 0.
struct Connections
{
  std::span<const nvcluster_Range>      ranges;
  std::span<const uint32_t>             targets;
  std::span<const float>                weights;
  std::span<const nvcluster_VertexBits> vertexBits;

  bool empty() const { return ranges.empty(); }
};

// Connections made from shared vertices: items sharing at least one vertex are
// neighbours, with bit j set for each local vertex j of the item that the
// neighbour also uses. Neighbours are listed in ascending item order; an item
// is never its own neighbour. Deterministic for any thread count.
struct MeshConnections
{
  std::vector<nvcluster_Range>      ranges;
  std::vector<uint32_t>             targets;
  std::vector<nvcluster_VertexBits> vertexBits;

  Connections view() const { return {ranges, targets, {}, vertexBits}; }
};

MeshConnections makeMeshConnections(bool parallel, std::span<const uint32_t> itemVertices, uint32_t itemCount,
                                    uint32_t itemVertexCount, uint32_t vertexCount);

// The vertex-underfill model of the reference (algorithm 2.3): how many
// clusters of at most maxVertices vertices a regular triangle grid of
// `vertices` unique vertices needs, given `cutVertices` duplicated on a cut.
float guessVertexClusters(float vertices, float cutVertices, float maxVertices);
// The vertices per cluster of `clusters` clusters of such a grid.
float verticesPerCluster(float vertices, float cutVertices, float clusters);

struct VertexUnderfillConfig
{
  uint32_t maxClusterSize;
  uint32_t maxClusterVertices;
  float    costUnderfill;
  float    costUnderfillVertices;
};

// The underfill cost of one side of m items and `uniqueVertices` vertices, in
// units of the node's half area: item-limited sides cost their missing items
// at costUnderfill, vertex-limited ones their missing vertices at
// costUnderfillVertices.
float sideUnderfillCost(uint32_t m, uint32_t uniqueVertices, float averageCutVertices, const VertexUnderfillConfig& c);

}  // namespace nvcluster
