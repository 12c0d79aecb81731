// Item connectivity: the connections the bisection reads, user-given or made
// from itemVertices. The costs they add to a split are in cost_model.hpp and
// connection_costs.hpp; doc/algorithm.md describes both.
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

}  // namespace nvcluster
