// One lookup of a scene argument: a built-in name (procedural.cpp) or a
// glTF file's path. Every command names scenes and results folders by it.
#pragma once

#include "scene/mesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// The built-in scene of that name, or nullptr.
const BuiltinScene* findBuiltinScene(const std::string& scene);
bool                isBuiltinScene(const std::string& scene);

// The scene's name as loadScene gives it, known before loading: a built-in
// scene's own, a file's stem. Results folders and sweep keys use it.
std::string sceneNameOf(const std::string& scene);

// A scene by built-in name (`triangles` its budget) or file path, with the
// file's cameras and the loader's warnings. Throws std::runtime_error with a
// one-line reason.
struct LoadedScene
{
  std::string              name;
  std::string              source;  // "built-in" or the path
  TriangleMesh             mesh;
  std::vector<Camera>      cameras;
  std::vector<std::string> warnings;  // for the command layer to print
};
LoadedScene loadScene(const std::string& scene, uint32_t triangles);

}  // namespace clusterlab
