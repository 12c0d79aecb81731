// The glTF 2.0 reader (.glb and .gltf), the only user of tinygltf. Its
// limits are in gltf_limits.hpp; what it refuses, doc/hostile-inputs.md.
#pragma once

#include "scene/mesh.hpp"

#include <string>
#include <vector>

namespace clusterlab {

// Every triangle primitive of a glTF 2.0 file (.glb or .gltf), in scene order
// with node transforms applied, and the file's perspective cameras.
// Primitives that are not triangles are skipped with a warning each.
struct GltfScene
{
  TriangleMesh             mesh;
  std::vector<Camera>      cameras;
  std::vector<std::string> warnings;
};
// Throws std::runtime_error with a one-line reason that starts with the path.
GltfScene loadGltf(const std::string& path);

}  // namespace clusterlab
