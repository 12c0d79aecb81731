// Triangle meshes as the harness sees them: world-space positions and triangle
// indices, plus the per-triangle boxes and centroids that clustering takes.
#pragma once

#include <nvcluster/nvcluster.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

using Vec3 = std::array<float, 3>;
using Tri  = std::array<uint32_t, 3>;

struct TriangleMesh
{
  std::vector<Vec3> positions;
  std::vector<Tri>  triangles;
};

// One box per triangle and its centre as the centroid (as the reference's
// samples and meshoptimizer do).
struct ClusterItems
{
  std::vector<nvcluster_AABB>  boxes;
  std::vector<nvcluster_Vec3f> centroids;

  nvcluster_Input input() const;
};

ClusterItems triangleItems(const TriangleMesh& mesh);

// A fractal-ish height field of about `triangles` triangles (two per grid
// quad), deterministic.
TriangleMesh makeTerrain(uint32_t triangles);

// Loads every triangle primitive of a glTF 2.0 file (.glb or .gltf), in scene
// order with node transforms applied. On failure returns false and sets error
// to one line.
bool loadGltf(const std::string& path, TriangleMesh& mesh, std::string& error);

}  // namespace clusterlab
