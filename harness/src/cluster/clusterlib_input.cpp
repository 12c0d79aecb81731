#include "cluster/clusterlib_input.hpp"

#include <algorithm>

namespace clusterlab {

const std::vector<std::string>& adjacencyNames()
{
  static const std::vector<std::string> names{"none", "edges", "vertices"};  // in the enum's order
  return names;
}

const std::string& adjacencyName(Adjacency adjacency)
{
  return adjacencyNames()[size_t(adjacency)];
}

std::optional<Adjacency> parseAdjacency(const std::string& name)
{
  const std::vector<std::string>& names = adjacencyNames();
  const auto                      found = std::find(names.begin(), names.end(), name);
  if(found == names.end())
    return std::nullopt;
  return Adjacency(found - names.begin());
}

ClusterlibInput makeClusterlibInput(const ClusterItems& items, std::span<const uint32_t> indices, uint32_t vertexCount,
                                    Adjacency adjacency, bool vertexLimit)
{
  ClusterlibInput result;
  result.input = items.input();
  if(adjacency != Adjacency::none)
  {
    result.connections = nvcluster::makeTriangleConnections(indices.data(), uint32_t(items.boxes.size()),
                                                            adjacency == Adjacency::edges
                                                                ? nvcluster::TriangleAdjacency::SharedEdges
                                                                : nvcluster::TriangleAdjacency::SharedVertices);
    result.connections.attach(result.input);
  }
  else if(vertexLimit)
  {
    result.input.itemVertices = indices.data();
    result.input.vertexCount  = vertexCount;
  }
  return result;
}

}  // namespace clusterlab
