// clusterlib's input for a triangle mesh, set up one way for the harness and
// the benchmarks: the item boxes and centroids, and, when asked for, the
// triangles' connections or their vertices.
#pragma once

#include "scene/mesh.hpp"

#include <nvcluster/nvcluster.h>
#include <nvcluster/nvcluster_connections.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace clusterlab {

// Which neighbours clusterlib is told about: none, triangles sharing an edge,
// or triangles sharing a vertex.
enum class Adjacency
{
  none,
  edges,
  vertices,
};

// The names `--adjacency` takes, in this order, and the conversions.
const std::vector<std::string>& adjacencyNames();
const std::string&              adjacencyName(Adjacency adjacency);
std::optional<Adjacency>        parseAdjacency(const std::string& name);

// The input and the connection arrays it points into. It also points into
// `items` and `indices` (3 per triangle), which the caller keeps alive while
// it is used.
struct ClusterlibInput
{
  nvcluster_Input            input{};
  nvcluster::ItemConnections connections;
};

// With an adjacency, the connections of that kind are attached; without one
// and with `vertexLimit`, the per-item vertices are (so clusterlib can hold
// maxClusterVertices).
ClusterlibInput makeClusterlibInput(const ClusterItems& items, std::span<const uint32_t> indices, uint32_t vertexCount,
                                    Adjacency adjacency, bool vertexLimit);

}  // namespace clusterlab
