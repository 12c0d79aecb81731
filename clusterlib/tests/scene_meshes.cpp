#include "scene_meshes.hpp"

#include "scene/gltf_loader.hpp"
#include "scene/mesh.hpp"
#include "scene/shared_scenes.hpp"

namespace test {

std::vector<std::string> sharedSceneNames()
{
  return {"bunny", "kicad_samtec_fmc", "q3_oa_minia", "q3_oacmpctf3", "torcs_forza", "fg_terrain_reykjavik"};
}

bool loadSharedScene(const std::string& name, Mesh& mesh)
{
  const std::string path = clusterlab::sharedScenePath(name);
  if(path.empty())
    return false;
  clusterlab::TriangleMesh loaded = clusterlab::loadGltf(path).mesh;  // throws: the test fails with the reason
  mesh.positions                  = std::move(loaded.positions);
  mesh.triangles                  = std::move(loaded.triangles);
  return !mesh.triangles.empty();
}

}  // namespace test
