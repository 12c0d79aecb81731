// The shared real meshes (../shared/scenes/*.glb) for the scene tests, loaded
// through the harness's glTF loader: only clusterlib_scene_tests links it.
#pragma once

#include "test_util.hpp"

#include <string>
#include <vector>

namespace test {

// Loads ../shared/scenes/NAME.glb; false when absent (callers then skip).
bool                     loadSharedScene(const std::string& name, Mesh& mesh);
std::vector<std::string> sharedSceneNames();

}  // namespace test
