#include "scene/mesh.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab {

nvcluster_Input ClusterItems::input() const
{
  nvcluster_Input in{};
  in.itemBoundingBoxes = boxes.data();
  in.itemCentroids     = centroids.data();
  in.itemCount         = uint32_t(boxes.size());
  return in;
}

namespace {

// coordinate(t, corner, axis) is the coordinate of triangle t's vertex `corner`.
template <class Coordinate> ClusterItems itemsOf(size_t triangles, const Coordinate& coordinate)
{
  ClusterItems items;
  items.boxes.resize(triangles);
  items.centroids.resize(triangles);
  for(size_t t = 0; t < triangles; ++t)
  {
    nvcluster_AABB& b = items.boxes[t];
    for(uint32_t k = 0; k < 3; ++k)
    {
      const float a = coordinate(t, 0, k), c = coordinate(t, 1, k), d = coordinate(t, 2, k);
      b.bboxMin[k] = std::min({a, c, d});
      b.bboxMax[k] = std::max({a, c, d});
    }
    items.centroids[t] = {(b.bboxMin[0] + b.bboxMax[0]) * 0.5f, (b.bboxMin[1] + b.bboxMax[1]) * 0.5f,
                          (b.bboxMin[2] + b.bboxMax[2]) * 0.5f};
  }
  return items;
}

}  // namespace

ClusterItems triangleItems(const TriangleMesh& mesh)
{
  return itemsOf(mesh.triangles.size(), [&](size_t t, uint32_t corner, uint32_t axis) {
    return mesh.positions[mesh.triangles[t][corner]][axis];
  });
}

ClusterItems triangleItems(std::span<const float> positions, std::span<const uint32_t> indices)
{
  return itemsOf(indices.size() / 3, [&](size_t t, uint32_t corner, uint32_t axis) {
    return positions[size_t(indices[t * 3 + corner]) * 3 + axis];
  });
}

std::vector<uint32_t> flattenIndices(const TriangleMesh& mesh)
{
  std::vector<uint32_t> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for(const Tri& t : mesh.triangles)
    indices.insert(indices.end(), t.begin(), t.end());
  return indices;
}

}  // namespace clusterlab
