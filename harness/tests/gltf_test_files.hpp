// What the glTF tests share: a small glTF writer (one buffer of positions
// and optional indices, one mesh, one node), the hostile files' base and
// the check that a load is refused with one clear line.
#pragma once

#include "base/json_depth.hpp"
#include "scene/gltf_limits.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/gltf_references.hpp"
#include "scene/mesh.hpp"
#include "test_scratch.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace clusterlab::test {

namespace fs = std::filesystem;

// A minimal glTF writer for the loader tests: one buffer of positions and
// optional indices, one mesh, one node.
struct GltfWriter
{
  std::vector<float>                   positions;
  std::vector<unsigned char>           indexBytes;
  int                                  indexComponent = 0;  // 5121, 5123, 5125 or 0 for none
  size_t                               indexCount     = 0;
  int                                  mode           = 4;
  std::string                          nodeExtra;       // e.g. a transform
  std::string                          primitiveExtra;  // e.g. an extension
  std::string                          uri;             // external buffer name (empty: data in .bin beside)
  std::function<void(nlohmann::json&)> patch;           // edits the JSON last, for hostile files

  nlohmann::json json(size_t binLength) const
  {
    nlohmann::json j;
    j["asset"]       = {{"version", "2.0"}};
    j["scene"]       = 0;
    j["scenes"]      = {{{"nodes", {0}}}};
    j["nodes"]       = {nlohmann::json::parse("{\"mesh\": 0" + nodeExtra + "}")};
    j["buffers"]     = {{{"byteLength", binLength}}};
    j["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions.size() * 4}}};
    j["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size() / 3}, {"type", "VEC3"}}};
    nlohmann::json primitive = nlohmann::json::parse(
        "{\"attributes\": {\"POSITION\": 0}, \"mode\": " + std::to_string(mode) + primitiveExtra + "}");
    if(indexComponent)
    {
      j["bufferViews"].push_back(
          {{"buffer", 0}, {"byteOffset", positions.size() * 4}, {"byteLength", indexBytes.size()}});
      j["accessors"].push_back(
          {{"bufferView", 1}, {"componentType", indexComponent}, {"count", indexCount}, {"type", "SCALAR"}});
      primitive["indices"] = 1;
    }
    j["meshes"] = {{{"primitives", {primitive}}}};
    if(patch)
      patch(j);
    return j;
  }
  std::vector<unsigned char> bin() const
  {
    std::vector<unsigned char> b((positions.size() * 4 + indexBytes.size() + 3) / 4 * 4, 0);
    std::memcpy(b.data(), positions.data(), positions.size() * 4);
    if(!indexBytes.empty())
      std::memcpy(b.data() + positions.size() * 4, indexBytes.data(), indexBytes.size());
    return b;
  }
  std::string writeGltf(const std::string& name) const
  {
    const fs::path path    = scratch(name + ".gltf");
    const auto     data    = bin();
    nlohmann::json j       = json(data.size());
    j["buffers"][0]["uri"] = uri.empty() ? name + ".bin" : uri;
    std::ofstream(path) << j.dump();
    std::ofstream(path.parent_path() / (name + ".bin"), std::ios::binary)
        .write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size()));
    return path.string();
  }
  std::string writeGlb(const std::string& name) const { return writeGlbText(name, json(bin().size()).dump()); }
  // A GLB of this writer's buffer with `text` as its JSON chunk.
  std::string writeGlbText(const std::string& name, std::string text) const
  {
    const auto data = bin();
    while(text.size() % 4)
      text.push_back(' ');
    const fs::path path = scratch(name + ".glb");
    std::ofstream  out(path, std::ios::binary);
    auto           u32 = [&](uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };  // little-endian host
    u32(0x46546C67), u32(2), u32(uint32_t(12 + 8 + text.size() + 8 + data.size()));
    u32(uint32_t(text.size())), u32(0x4E4F534A);
    out.write(text.data(), std::streamsize(text.size()));
    u32(uint32_t(data.size())), u32(0x004E4942);
    out.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size()));
    return path.string();
  }
  template <class T> void setIndices(const std::vector<uint32_t>& indices, int component)
  {
    indexComponent = component;
    indexCount     = indices.size();
    indexBytes.assign(indices.size() * sizeof(T), 0);
    for(size_t k = 0; k < indices.size(); ++k)
    {
      const T v = T(indices[k]);
      std::memcpy(indexBytes.data() + k * sizeof(T), &v, sizeof(T));
    }
  }
};

inline GltfWriter gridWriter()
{
  GltfWriter w;
  for(int y = 0; y < 3; ++y)
    for(int x = 0; x < 3; ++x)
      w.positions.insert(w.positions.end(), {float(x), float(y), 0.0f});
  return w;
}

// The triangle count, or size_t(-1) with the error's one line in `error`.
inline size_t loadTriangles(const std::string& path, std::string& error)
{
  try
  {
    return loadGltf(path).mesh.triangles.size();
  }
  catch(const std::runtime_error& e)
  {
    error = e.what();
    return size_t(-1);
  }
}

// A triangle list of the grid, 2 triangles, the base of the hostile files.
inline GltfWriter twoTriangles()
{
  GltfWriter w = gridWriter();
  w.setIndices<uint16_t>({0, 1, 4, 0, 4, 3}, 5123);
  return w;
}

// The file's JSON text with `insert` just inside its outermost object.
inline std::string withMember(const GltfWriter& w, const std::string& insert)
{
  std::string text = w.json(w.bin().size()).dump();
  return text.insert(1, insert + ",");
}

inline std::string writeText(const std::string& name, const std::string& text)
{
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// Expects the load to fail with one line that starts with the path and holds `what`.
inline void expectRefused(const std::string& path, const std::string& what)
{
  std::string error;
  EXPECT_EQ(loadTriangles(path, error), size_t(-1)) << path;
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_NE(error.find(what), std::string::npos) << "expected '" << what << "' in: " << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(error.find("vector::"), std::string::npos) << error;
  EXPECT_EQ(error.find("std::"), std::string::npos) << error;
}

// One node per entry of `children`, with those children; every node holds
// mesh 0, or only node `meshNode` when it is given.
inline void setNodes(nlohmann::json& j, const std::vector<std::vector<int>>& children, int meshNode = -1)
{
  j["nodes"] = nlohmann::json::array();
  for(size_t k = 0; k < children.size(); ++k)
  {
    nlohmann::json node = nlohmann::json::object();
    if(meshNode < 0 || size_t(meshNode) == k)
      node["mesh"] = 0;
    if(!children[k].empty())
      node["children"] = children[k];
    j["nodes"].push_back(node);
  }
}

// A chain of `count` nodes, node k the parent of k + 1 (`twice`: listed twice).
inline std::vector<std::vector<int>> chain(int count, bool twice)
{
  std::vector<std::vector<int>> children(static_cast<size_t>(count));
  for(int k = 0; k + 1 < count; ++k)
    children[size_t(k)] = twice ? std::vector<int>{k + 1, k + 1} : std::vector<int>{k + 1};
  return children;
}

}  // namespace clusterlab::test
