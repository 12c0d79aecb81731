// The index, offset and count fields of a glTF file's JSON, checked on the
// raw JSON before tinygltf reads it: tinygltf reads an explicit -1 reference
// as "absent", wraps a mesh index of 2^32 to 0 and reads a negative
// byteOffset as 0, so that such a file would load silently as another one.
#pragma once

#include <string_view>

namespace clusterlab {

// Throws std::runtime_error with a one-line reason (without the file's path)
// naming the first field that is not a non-negative integer in its range:
// a reference must name an element of the array it refers to
// ("nodes[0].mesh is -1, not an index of meshes (there are 1)"), an offset,
// length or count must lie in 0 to 4294967295, a byteStride in 4 to 252, a
// primitive mode in 0 to 6. An array or object of the wrong type is refused
// too. Text that is not JSON passes: tinygltf's parser reports it. Call it
// only on text whose nesting depth is bounded (json_depth.hpp): the JSON
// parser recurses once per level.
void checkGltfReferences(std::string_view json);

}  // namespace clusterlab
