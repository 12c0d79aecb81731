// Triangle meshes as the harness sees them: world-space positions and triangle
// indices, plus the per-triangle boxes and centroids that clustering takes.
#pragma once

#include "base/vec3.hpp"

#include <nvcluster/nvcluster.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace clusterlab {

using Tri = std::array<uint32_t, 3>;

// Beyond every coordinate and distance of a scene: the start of a running
// minimum (its negation of a maximum) and the end of a ray without end. It is
// finite so that arithmetic on it stays finite.
inline constexpr float kHuge = 3e38f;

// A scene, built-in or read from a file (every mesh instance counted), holds
// at most this many triangles: the one limit of --triangles and the loader.
inline constexpr uint64_t kMaxSceneTriangles = 100'000'000;

struct TriangleMesh
{
  std::vector<Vec3> positions;
  std::vector<Tri>  triangles;
};

// One box per triangle, and the box's centre (not the vertex mean) as the
// centroid: meshoptimizer and NVIDIA's own sample code take the same point,
// so clusterings compare with theirs.
struct ClusterItems
{
  std::vector<nvcluster_AABB>  boxes;
  std::vector<nvcluster_Vec3f> centroids;

  nvcluster_Input input() const;
};

ClusterItems triangleItems(const TriangleMesh& mesh);
// The same of triangles given as flat arrays: `positions` 3 floats per
// vertex, `indices` 3 per triangle, each below positions.size() / 3 (the
// caller checks).
ClusterItems triangleItems(std::span<const float> positions, std::span<const uint32_t> indices);

// Built-in procedural scenes (procedural.cpp), deterministic, of about
// `triangles` triangles.
TriangleMesh makeTerrain(uint32_t triangles);  // a height field, two triangles per grid quad
TriangleMesh makeCity(uint32_t triangles);     // boxes of mixed sizes on a grid
TriangleMesh makeFoliage(uint32_t triangles);  // trunks with many thin leaf triangles
TriangleMesh makeSpheres(uint32_t triangles);  // scattered tessellated spheres of mixed sizes

struct BuiltinScene
{
  const char* name;
  const char* description;
  TriangleMesh (*make)(uint32_t triangles);
};
const std::vector<BuiltinScene>& builtinScenes();

// A pinhole camera: its position, a point it looks at, its up vector and
// vertical field of view (radians). These four are what run.json records and
// --camera gives, so a recorded camera traces the same rays bit for bit: the
// direction is always worked out as target - position, never stored.
struct Camera
{
  Vec3  position{0, 0, 0};
  Vec3  target{0, 0, -1};
  Vec3  up{0, 1, 0};
  float yfov = 0.8f;

  Vec3 forward() const { return {target[0] - position[0], target[1] - position[1], target[2] - position[2]}; }
};

// The triangles' vertex indices in one array, 3 per triangle (the layout
// clusterlib and meshoptimizer take).
std::vector<uint32_t> flattenIndices(const TriangleMesh& mesh);

}  // namespace clusterlab
