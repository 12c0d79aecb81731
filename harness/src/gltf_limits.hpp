// The limits of the glTF loader: what a file may ask of it before it is
// refused. Each is far beyond any real scene and keeps a hostile file from
// exhausting the stack, memory or 32-bit indices.
#pragma once

#include <cstddef>
#include <cstdint>

namespace clusterlab {

// JSON nesting (objects and arrays) deeper than this is refused before
// tinygltf parses it: its parser and its conversion of `extras` and
// `extensions` recurse once per level. glTF itself needs fewer than 10 levels.
inline constexpr size_t kMaxJsonDepth = 256;

// The instanced scene (every mesh once per node that uses it) may hold at most
// this many triangles, as a built-in scene (kMaxTriangles in run.hpp), and
// this many vertices (three per triangle of an unindexed mesh); counted
// before anything is allocated. Vertex indices stay 32-bit.
inline constexpr uint64_t kMaxSceneTriangles = 100'000'000;
inline constexpr uint64_t kMaxSceneVertices  = 3 * kMaxSceneTriangles;

// A .glb's length field and tinygltf's parser are 32-bit: a scene file, or a
// buffer file it names, of 4 GiB or more is refused.
inline constexpr uint64_t kMaxGltfFileBytes = 0xffffffffull;

}  // namespace clusterlab
