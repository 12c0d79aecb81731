#include "scene_guarantees.hpp"

#include "fuzz_files.hpp"
#include "scene/gltf_limits.hpp"
#include "scene/gltf_loader.hpp"

#include <cmath>

namespace clusterlab::fuzz {
namespace {

bool finite(const Vec3& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

void requireSceneGuarantees(const GltfScene& scene)
{
  const TriangleMesh& mesh = scene.mesh;
  require(mesh.triangles.size() <= kMaxSceneTriangles, "the triangle count is within the loader's limit");
  require(mesh.positions.size() <= kMaxSceneVertices, "the vertex count is within the loader's limit");
  for(const Tri& t : mesh.triangles)
    for(uint32_t v : t)
      require(v < mesh.positions.size(), "every triangle index names a vertex");
  for(const Vec3& p : mesh.positions)
    require(finite(p), "every vertex is finite");
  for(const std::string& w : scene.warnings)
    require(w.find('\n') == std::string::npos, "every warning is one line");
}

}  // namespace clusterlab::fuzz
