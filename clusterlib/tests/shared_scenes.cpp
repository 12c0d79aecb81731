#include "shared_scenes.hpp"

#include "mesh.hpp"

#include <filesystem>

namespace test {

std::string sharedScenePath(const std::string& name)
{
  // Tests run from the build tree; the shared folder sits beside the checkout.
  for(const char* root : {CLUSTERLAB_SOURCE_DIR "/../shared/scenes/", "../shared/scenes/"})
  {
    const std::string path = std::string(root) + name + ".glb";
    if(std::filesystem::exists(path))
      return path;
  }
  return {};
}

std::vector<std::string> sharedSceneNames()
{
  return {"bunny", "kicad_samtec_fmc", "q3_oa_minia", "q3_oacmpctf3", "torcs_forza", "fg_terrain_reykjavik"};
}

bool loadSharedScene(const std::string& name, Mesh& mesh)
{
  const std::string path = sharedScenePath(name);
  std::string       error;
  if(path.empty())
    return false;
  clusterlab::TriangleMesh loaded;
  EXPECT_TRUE(clusterlab::loadGltf(path, loaded, error)) << error;
  mesh.positions = std::move(loaded.positions);
  mesh.triangles = std::move(loaded.triangles);
  return !mesh.triangles.empty();
}

}  // namespace test
