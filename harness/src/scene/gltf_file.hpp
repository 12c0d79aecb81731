// A glTF scene's files before tinygltf sees them: what kind of file a path
// names (so that a FIFO is never opened), the scene file's bytes, its GLB
// container recognised by the magic bytes and checked, and its JSON's nesting
// depth (gltf_limits.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace clusterlab {

// Empty when `path` names a regular file (after symbolic links); otherwise
// why not, as a phrase: "no such file", "is a directory", "is a FIFO", ...
std::string notRegularFileReason(const std::filesystem::path& path);

struct GltfBytes
{
  std::vector<unsigned char> bytes;
  bool                       binary = false;  // a GLB container (by its magic bytes)
};

// The checked bytes of a scene file. Throws std::runtime_error with a reason
// that does not start with the path.
GltfBytes readGltfFile(const std::filesystem::path& path);

}  // namespace clusterlab
