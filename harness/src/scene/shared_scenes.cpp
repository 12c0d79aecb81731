#include "scene/shared_scenes.hpp"

#include <filesystem>

namespace clusterlab {

std::string sharedScenePath(const std::string& name)
{
  for(const std::string& root :
      {std::string(CLUSTERLAB_SOURCE_DIR) + "/../shared/scenes/", std::string("../shared/scenes/")})
    if(std::filesystem::exists(root + name + ".glb"))
      return root + name + ".glb";
  return {};
}

}  // namespace clusterlab
