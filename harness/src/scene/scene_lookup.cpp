#include "scene/scene_lookup.hpp"

#include "scene/gltf_loader.hpp"

#include <filesystem>
#include <stdexcept>

namespace clusterlab {

const BuiltinScene* findBuiltinScene(const std::string& scene)
{
  for(const BuiltinScene& b : builtinScenes())
    if(scene == b.name)
      return &b;
  return nullptr;
}

bool isBuiltinScene(const std::string& scene)
{
  return findBuiltinScene(scene) != nullptr;
}

std::string sceneNameOf(const std::string& scene)
{
  return isBuiltinScene(scene) ? scene : std::filesystem::path(scene).stem().string();
}

LoadedScene loadScene(const std::string& scene, uint32_t triangles)
{
  LoadedScene loaded;
  loaded.name = sceneNameOf(scene);
  if(const BuiltinScene* builtin = findBuiltinScene(scene))
  {
    loaded.source = "built-in";
    loaded.mesh   = builtin->make(triangles);
    return loaded;
  }
  std::error_code ec;  // a symlink loop is "something there", which the glTF reader refuses by name
  if(!std::filesystem::exists(std::filesystem::symlink_status(scene, ec)))
    throw std::runtime_error("no built-in scene or file named '" + scene + "' (clusterlab scenes lists the built-ins)");
  GltfScene gltf = loadGltf(scene);
  if(gltf.mesh.triangles.empty())
    throw std::runtime_error(scene + ": no triangles to trace");
  loaded.source   = scene;
  loaded.mesh     = std::move(gltf.mesh);
  loaded.cameras  = std::move(gltf.cameras);
  loaded.warnings = std::move(gltf.warnings);
  return loaded;
}

}  // namespace clusterlab
