#include "mesh.hpp"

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

TriangleMesh makeTerrain(uint32_t triangles)
{
  const uint32_t side = std::max(1u, uint32_t(std::sqrt(double(triangles) / 2.0)));
  // A few octaves of sines: smooth hills with rougher detail, like real terrain.
  auto height = [](float x, float z) {
    return 6.0f * std::sin(x * 0.021f) * std::cos(z * 0.017f) + 2.0f * std::sin(x * 0.083f + z * 0.061f)
           + 0.5f * std::sin(x * 0.37f - z * 0.29f);
  };
  TriangleMesh mesh;
  mesh.positions.reserve(size_t(side + 1) * (side + 1));
  for(uint32_t z = 0; z <= side; ++z)
    for(uint32_t x = 0; x <= side; ++x)
      mesh.positions.push_back({float(x), height(float(x), float(z)), float(z)});
  mesh.triangles.reserve(size_t(side) * side * 2);
  for(uint32_t z = 0; z < side; ++z)
    for(uint32_t x = 0; x < side; ++x)
    {
      const uint32_t v = z * (side + 1) + x;
      mesh.triangles.push_back({v, v + 1, v + side + 2});
      mesh.triangles.push_back({v, v + side + 2, v + side + 1});
    }
  return mesh;
}

}  // namespace clusterlab
