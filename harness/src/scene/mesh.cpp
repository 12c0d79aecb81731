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

ClusterItems triangleItems(const TriangleMesh& mesh)
{
  ClusterItems items;
  items.boxes.resize(mesh.triangles.size());
  items.centroids.resize(mesh.triangles.size());
  for(size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    nvcluster_AABB& b = items.boxes[t];
    for(int k = 0; k < 3; ++k)
    {
      const float a = mesh.positions[mesh.triangles[t][0]][size_t(k)];
      const float c = mesh.positions[mesh.triangles[t][1]][size_t(k)];
      const float d = mesh.positions[mesh.triangles[t][2]][size_t(k)];
      b.bboxMin[k]  = std::min({a, c, d});
      b.bboxMax[k]  = std::max({a, c, d});
    }
    items.centroids[t] = {(b.bboxMin[0] + b.bboxMax[0]) * 0.5f, (b.bboxMin[1] + b.bboxMax[1]) * 0.5f,
                          (b.bboxMin[2] + b.bboxMax[2]) * 0.5f};
  }
  return items;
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
