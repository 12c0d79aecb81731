// What a loaded glTF scene guarantees to everything after the loader, checked
// by the fuzz targets on every input that loads.
#pragma once

#include "scene/gltf_loader.hpp"
#include "scene/mesh.hpp"

namespace clusterlab::fuzz {

// Aborts unless: every triangle's indices name a vertex, every vertex is
// finite, the counts stay within gltf_limits.hpp (32-bit indices), and every
// warning is one line. Cameras are not the loader's to judge: a node's matrix
// may put one anywhere, and traceable_scene.cpp refuses what cannot be traced.
void requireSceneGuarantees(const GltfScene& scene);

}  // namespace clusterlab::fuzz
