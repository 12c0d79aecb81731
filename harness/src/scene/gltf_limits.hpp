// The limits of the glTF loader: what a file may ask of it before it is
// refused. Each is far beyond any real scene and keeps a hostile file from
// exhausting the stack, memory or 32-bit indices.
#pragma once

#include "base/json_depth.hpp"
#include "scene/mesh.hpp"

#include <cstddef>
#include <cstdint>

namespace clusterlab {

// The instanced scene (every mesh once per node that uses it) may hold at most
// kMaxSceneTriangles (mesh.hpp), as a built-in scene, and this many vertices
// (three per triangle of an unindexed mesh); counted before anything is
// allocated. Vertex indices stay 32-bit. JSON nesting: kMaxJsonDepth
// (base/json_depth.hpp).
inline constexpr uint64_t kMaxSceneVertices = 3 * kMaxSceneTriangles;

// A .glb's length field and tinygltf's parser are 32-bit: a scene file, or a
// buffer file it names, of 4 GiB or more is refused.
inline constexpr uint64_t kMaxGltfFileBytes = 0xffffffffull;

}  // namespace clusterlab
