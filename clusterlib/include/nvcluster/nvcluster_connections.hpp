// clusterlib: header-only helper that builds item connectivity for a triangle
// mesh from its index buffer, in one call:
//
//   nvcluster::ItemConnections connections =
//       nvcluster::makeTriangleConnections(indices, triangleCount, nvcluster::TriangleAdjacency::SharedEdges);
//   connections.attach(input);  // sets the connection fields of nvcluster_Input
//
// Neighbours are triangles sharing an edge (SharedEdges) or at least one vertex
// (SharedVertices). Weights are the number of distinct shared vertices (so 2 for an edge
// neighbour, 1 for a vertex-only neighbour), and vertex bits mark the shared
// local vertices, so the result serves both the ratio cut and
// maxClusterVertices. With SharedEdges, vertices shared only through a corner
// are not connected, so vertex counts under a limit are conservative (a
// cluster may hold fewer unique vertices than counted, never more).
// Connections come in both directions with equal weights, targets ascending.
#pragma once

#include <nvcluster/nvcluster.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace nvcluster {

enum class TriangleAdjacency
{
  SharedEdges,
  SharedVertices,
};

struct ItemConnections
{
  std::vector<nvcluster_Range>      itemConnectionRanges;
  std::vector<uint32_t>             connectionTargetItems;
  std::vector<float>                connectionWeights;
  std::vector<nvcluster_VertexBits> connectionVertexBits;

  // Points the input's connection fields at these arrays.
  void attach(nvcluster_Input& input) const
  {
    input.itemConnectionRanges  = itemConnectionRanges.data();
    input.connectionTargetItems = connectionTargetItems.data();
    input.connectionWeights     = connectionWeights.data();
    input.connectionVertexBits  = connectionVertexBits.data();
    input.connectionCount       = uint32_t(connectionTargetItems.size());
  }
};

// indices: 3 per triangle. Triangles with repeated indices share those
// vertices with their neighbours like any other.
inline ItemConnections makeTriangleConnections(const uint32_t* indices, uint32_t triangleCount,
                                               TriangleAdjacency adjacency)
{
  // (vertex, triangle, local corner), sorted by vertex: the triangles around each vertex.
  struct Corner
  {
    uint32_t vertex, triangle, local;
    bool     operator<(const Corner& o) const
    {
      return vertex != o.vertex ? vertex < o.vertex
                                : (triangle != o.triangle ? triangle < o.triangle : local < o.local);
    }
  };
  std::vector<Corner> corners(size_t(triangleCount) * 3);
  for(uint32_t t = 0; t < triangleCount; ++t)
    for(uint32_t j = 0; j < 3; ++j)
      corners[size_t(t) * 3 + j] = Corner{indices[size_t(t) * 3 + j], t, j};
  std::sort(corners.begin(), corners.end());

  // Every pair of distinct triangles around a vertex, with the corner bit of the first.
  struct Pair
  {
    uint32_t from, to, vertex, bit;
    bool     operator<(const Pair& o) const
    {
      return from != o.from ? from < o.from : (to != o.to ? to < o.to : vertex < o.vertex);
    }
  };
  std::vector<Pair> pairs;
  for(size_t begin = 0; begin < corners.size();)
  {
    size_t end = begin + 1;
    while(end < corners.size() && corners[end].vertex == corners[begin].vertex)
      ++end;
    for(size_t a = begin; a < end; ++a)
      for(size_t b = begin; b < end; ++b)
        if(corners[a].triangle != corners[b].triangle)
          pairs.push_back(Pair{corners[a].triangle, corners[b].triangle, corners[a].vertex, 1u << corners[a].local});
    begin = end;
  }
  std::sort(pairs.begin(), pairs.end());

  ItemConnections result;
  result.itemConnectionRanges.assign(triangleCount, nvcluster_Range{0, 0});
  for(size_t begin = 0; begin < pairs.size();)
  {
    // The pairs of one (from, to): their distinct vertices are the shared ones,
    // the same count in both directions.
    size_t   end    = begin;
    uint32_t bits   = 0;
    uint32_t shared = 0;
    while(end < pairs.size() && pairs[end].from == pairs[begin].from && pairs[end].to == pairs[begin].to)
    {
      shared += (end == begin || pairs[end].vertex != pairs[end - 1].vertex) ? 1u : 0u;
      bits |= pairs[end++].bit;
    }
    if(adjacency == TriangleAdjacency::SharedVertices || shared >= 2)
    {
      nvcluster_Range& range = result.itemConnectionRanges[pairs[begin].from];
      if(range.count++ == 0)
        range.offset = uint32_t(result.connectionTargetItems.size());
      result.connectionTargetItems.push_back(pairs[begin].to);
      result.connectionWeights.push_back(float(shared));
      result.connectionVertexBits.push_back(nvcluster_VertexBits(bits));
    }
    begin = end;
  }
  // Triangles without neighbours point at the end of the arrays.
  for(nvcluster_Range& range : result.itemConnectionRanges)
    if(range.count == 0)
      range.offset = uint32_t(result.connectionTargetItems.size());
  return result;
}

}  // namespace nvcluster
