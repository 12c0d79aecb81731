// `clusterlab run`: the whole pipeline, from a scene to a results folder.
#pragma once

#include "methods.hpp"
#include "tracing.hpp"

#include <string>
#include <vector>

namespace clusterlab {

struct RunOptions
{
  std::string              scene     = "terrain";  // a built-in name or a .gltf/.glb path
  uint32_t                 triangles = 1'000'000;  // budget of a built-in scene
  std::vector<std::string> methods{"clusterlib", "morton", "index"};
  ClusterSettings          cluster;
  std::string              clustersFile;    // evaluate this .clu instead of making one
  std::string              exportClusters;  // folder for METHOD.clu
  TraceSettings            trace;
  uint32_t                 views = 1;
  std::string              out;  // results folder; default results/runs/SCENE-TIME
  bool                     images = true;
  std::string              commandLine;
};

// Runs and writes the results folder; returns its path. Throws
// std::runtime_error with a one-line reason.
std::string runClusterlab(const RunOptions& options);

// Loads a scene by built-in name or file path (with cameras when the file has
// them). Throws std::runtime_error.
struct LoadedScene
{
  std::string         name;
  std::string         source;  // "built-in" or the path
  TriangleMesh        mesh;
  std::vector<Camera> cameras;
};
LoadedScene loadScene(const std::string& scene, uint32_t triangles);

}  // namespace clusterlab
