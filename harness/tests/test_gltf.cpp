// glTF loading: every layout, node transforms, and one clear error for each
// kind of broken file.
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

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;

namespace {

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

GltfWriter gridWriter()
{
  GltfWriter w;
  for(int y = 0; y < 3; ++y)
    for(int x = 0; x < 3; ++x)
      w.positions.insert(w.positions.end(), {float(x), float(y), 0.0f});
  return w;
}

// The triangle count, or size_t(-1) with the error's one line in `error`.
size_t loadTriangles(const std::string& path, std::string& error)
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

}  // namespace

TEST(Gltf, EveryLayoutLoads)
{
  // A 3x3 vertex grid: 8 triangles as a list, in u8, u16 and u32 indices.
  const std::vector<uint32_t> list{0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 3, 4, 7, 3, 7, 6, 4, 5, 8, 4, 8, 7};
  std::string                 error;
  GltfWriter                  w = gridWriter();
  w.setIndices<uint8_t>(list, 5121);
  EXPECT_EQ(loadTriangles(w.writeGltf("list_u8"), error), 8u) << error;
  w.setIndices<uint16_t>(list, 5123);
  EXPECT_EQ(loadTriangles(w.writeGlb("list_u16"), error), 8u) << error;
  w.setIndices<uint32_t>(list, 5125);
  EXPECT_EQ(loadTriangles(w.writeGlb("list_u32"), error), 8u) << error;
  // A strip of 6 indices: 4 triangles; a fan of 5: 3 triangles.
  w.mode = 5;
  w.setIndices<uint16_t>({0, 3, 1, 4, 2, 5}, 5123);
  EXPECT_EQ(loadTriangles(w.writeGlb("strip"), error), 4u) << error;
  w.mode = 6;
  w.setIndices<uint16_t>({4, 0, 1, 2, 5}, 5123);
  EXPECT_EQ(loadTriangles(w.writeGlb("fan"), error), 3u) << error;
  // No indices: 9 vertices as a list make 3 triangles.
  w.mode           = 4;
  w.indexComponent = 0;
  EXPECT_EQ(loadTriangles(w.writeGltf("unindexed"), error), 3u) << error;
  // Points are skipped (with a warning), not an error.
  w.mode                 = 0;
  const GltfScene points = loadGltf(w.writeGltf("points"));
  EXPECT_TRUE(points.mesh.triangles.empty());
  ASSERT_EQ(points.warnings.size(), 1u);
  EXPECT_NE(points.warnings[0].find("not triangles"), std::string::npos) << points.warnings[0];
}

TEST(Gltf, NodeTransformsAreApplied)
{
  GltfWriter w = gridWriter();
  w.setIndices<uint16_t>({0, 1, 4}, 5123);
  w.nodeExtra             = ", \"translation\": [10, 0, 0], \"scale\": [2, 2, 2]";
  const TriangleMesh mesh = loadGltf(w.writeGlb("transform")).mesh;
  EXPECT_FLOAT_EQ(mesh.positions[1][0], 12.0f);  // (1, 0, 0) scaled by 2, moved by 10
  EXPECT_FLOAT_EQ(mesh.positions[4][1], 2.0f);
}

TEST(Gltf, BrokenFilesGiveOneClearError)
{
  std::string error;
  GltfWriter  w = gridWriter();
  w.setIndices<uint16_t>({0, 1, 4, 0, 4, 3}, 5123);
  const std::string good = w.writeGlb("good");
  ASSERT_EQ(loadTriangles(good, error), 2u) << error;

  // Missing file; the error starts with the path.
  EXPECT_EQ(loadTriangles(scratch("missing.glb").string(), error), size_t(-1));
  EXPECT_EQ(error.rfind(scratch("missing.glb").string(), 0), 0u) << error;
  EXPECT_NE(error.find("no such file"), std::string::npos) << error;
  // Truncated .glb.
  {
    std::ifstream in(good, std::ios::binary);
    std::string   bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for(size_t cut : {size_t(5), size_t(20), bytes.size() / 2, bytes.size() - 3})
    {
      const fs::path p = scratch("truncated.glb");
      std::ofstream(p, std::ios::binary) << bytes.substr(0, cut);
      EXPECT_EQ(loadTriangles(p.string(), error), size_t(-1)) << cut;
      EXPECT_FALSE(error.empty());
      EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
    }
  }
  // Bad JSON.
  {
    const fs::path p = scratch("bad.gltf");
    std::ofstream(p) << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
    EXPECT_EQ(loadTriangles(p.string(), error), size_t(-1));
  }
  // Index out of range.
  w.setIndices<uint16_t>({0, 1, 40}, 5123);
  EXPECT_EQ(loadTriangles(w.writeGlb("index_range"), error), size_t(-1));
  EXPECT_NE(error.find("index out of range"), std::string::npos) << error;
  // Accessor reaching past its buffer.
  w.setIndices<uint16_t>({0, 1, 4}, 5123);
  w.indexCount = 3000;
  EXPECT_EQ(loadTriangles(w.writeGlb("accessor_range"), error), size_t(-1));
  EXPECT_FALSE(error.empty());
  w.indexCount = 3;
  // NaN positions.
  {
    GltfWriter n   = w;
    n.positions[4] = std::nanf("");
    EXPECT_EQ(loadTriangles(n.writeGlb("nan"), error), size_t(-1));
    EXPECT_NE(error.find("non-finite"), std::string::npos) << error;
  }
  // A buffer URI outside the file's folder.
  {
    // The file exists (a copy of the real buffer one folder up), so only the
    // folder rule refuses it.
    GltfWriter        o    = w;
    const std::string path = o.writeGltf("outside");
    fs::copy_file(fs::path(path).parent_path() / "outside.bin",
                  fs::path(path).parent_path().parent_path() / "outside.bin", fs::copy_options::overwrite_existing);
    nlohmann::json j;
    std::ifstream(path) >> j;
    j["buffers"][0]["uri"] = "../outside.bin";
    std::ofstream(path) << j.dump();
    EXPECT_EQ(loadTriangles(path, error), size_t(-1));
    EXPECT_NE(error.find("outside"), std::string::npos) << error;
  }
  // A Draco-compressed primitive.
  {
    GltfWriter d = w;
    d.primitiveExtra =
        ", \"extensions\": {\"KHR_draco_mesh_compression\": {\"bufferView\": 0, \"attributes\": {\"POSITION\": 0}}}";
    EXPECT_EQ(loadTriangles(d.writeGlb("draco"), error), size_t(-1));
    EXPECT_NE(error.find("compression"), std::string::npos) << error;
  }
}

namespace {

// A triangle list of the grid, 2 triangles, the base of the hostile files.
GltfWriter twoTriangles()
{
  GltfWriter w = gridWriter();
  w.setIndices<uint16_t>({0, 1, 4, 0, 4, 3}, 5123);
  return w;
}

// The file's JSON text with `insert` just inside its outermost object.
std::string withMember(const GltfWriter& w, const std::string& insert)
{
  std::string text = w.json(w.bin().size()).dump();
  return text.insert(1, insert + ",");
}

std::string writeText(const std::string& name, const std::string& text)
{
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// Expects the load to fail with one line that starts with the path and holds `what`.
void expectRefused(const std::string& path, const std::string& what)
{
  std::string error;
  EXPECT_EQ(loadTriangles(path, error), size_t(-1)) << path;
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_NE(error.find(what), std::string::npos) << "expected '" << what << "' in: " << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(error.find("vector::"), std::string::npos) << error;
  EXPECT_EQ(error.find("std::"), std::string::npos) << error;
}

}  // namespace

// Sizes that wrap 64 bits (count times stride) once passed the bounds check.
TEST(GltfHostile, AccessorSizesThatWrapAreRefused)
{
  // 2^62 positions of 12 bytes: count * stride wraps to 0, the old end
  // (count - 1) * 12 + 12 too, and the copy read far past the buffer.
  GltfWriter w = twoTriangles();
  w.patch      = [](nlohmann::json& j) { j["accessors"][0]["count"] = uint64_t(1) << 62; };
  expectRefused(w.writeGlb("wrap_count"), "accessors[0].count is 4611686018427387904, not in 0 to 4294967295");
  // A byteOffset of 2^64 - 36 with 3 positions: the end wraps to 0 and the
  // data pointer to 36 bytes before the buffer.
  w.patch = [](nlohmann::json& j) {
    j["accessors"][0]["count"]      = 3;
    j["accessors"][0]["byteOffset"] = ~uint64_t(0) - 35;
  };
  expectRefused(w.writeGlb("wrap_offset"), "accessors[0].byteOffset is 18446744073709551580, not in 0 to 4294967295");
  // An index accessor of 2^63 + 2 u16 elements: (count - 1) * 2 wraps to 2.
  w.patch = [](nlohmann::json& j) { j["accessors"][1]["count"] = (uint64_t(1) << 63) + 3; };
  expectRefused(w.writeGlb("wrap_index_count"), "accessors[1].count is 9223372036854775811, not in 0 to 4294967295");
  w.patch = [](nlohmann::json& j) { j["accessors"][1]["byteOffset"] = ~uint64_t(0) - 3; };
  expectRefused(w.writeGlb("wrap_index_offset"), "accessors[1].byteOffset is 18446744073709551612, not in 0 to");
  // A buffer view past its buffer, by offset and by a length that wraps.
  w.patch = [](nlohmann::json& j) { j["bufferViews"][0]["byteOffset"] = ~uint64_t(0) - 7; };
  expectRefused(w.writeGlb("wrap_view_offset"), "bufferViews[0].byteOffset is 18446744073709551608, not in 0 to");
  // Within the 4 GiB that any offset can have, the loader's own check refuses it.
  w.patch = [](nlohmann::json& j) { j["bufferViews"][0]["byteOffset"] = 4294967295u; };
  expectRefused(w.writeGlb("far_view_offset"), "buffer view 0 reaches outside its buffer");
  w.patch = [](nlohmann::json& j) { j["accessors"][1]["byteOffset"] = 4294967295u; };
  expectRefused(w.writeGlb("far_index_offset"), "accessor 1 reaches outside its buffer view");
  w.patch = [](nlohmann::json& j) { j["bufferViews"][1]["byteLength"] = ~uint64_t(0); };
  expectRefused(w.writeGlb("wrap_view_length"), "bufferViews[1].byteLength is 18446744073709551615, not in 0 to");
  w.patch = [](nlohmann::json& j) { j["bufferViews"][1]["byteLength"] = 4294967295u; };
  expectRefused(w.writeGlb("long_view_length"), "buffer view 1 reaches outside its buffer");
  // Exactly up to the end still loads: the last position ends the view.
  w.patch = [](nlohmann::json& j) { j["accessors"][0]["count"] = 9; };
  std::string error;
  EXPECT_EQ(loadTriangles(w.writeGlb("exact_end"), error), 2u) << error;
  w.patch = [](nlohmann::json& j) { j["accessors"][0]["count"] = 10; };
  expectRefused(w.writeGlb("one_past_end"), "accessor 0 reaches outside its buffer view");
}

TEST(GltfHostile, JsonDepthIsMeasuredWithoutCountingStrings)
{
  EXPECT_FALSE(jsonNestedDeeperThan("{}", 1));
  EXPECT_TRUE(jsonNestedDeeperThan("{\"a\": []}", 1));
  EXPECT_FALSE(jsonNestedDeeperThan("{\"a\": []}", 2));
  EXPECT_FALSE(jsonNestedDeeperThan("[\"[[[{{\"]", 1));
  EXPECT_FALSE(jsonNestedDeeperThan("[\"\\\"[[[\", \"\\\\\"]", 1));  // an escaped quote, then an escaped backslash
  EXPECT_TRUE(jsonNestedDeeperThan("[\"\\\\\", [[]]]", 2));          // the string ends after \\ .
  EXPECT_FALSE(jsonNestedDeeperThan("[]]]][]", 1));                  // stray closers do not go below zero
}

// Deep nesting: tinygltf recursed once per level and overflowed the stack.
TEST(GltfHostile, DeeplyNestedJsonIsRefused)
{
  const GltfWriter w      = twoTriangles();
  const auto       nested = [](size_t levels) {
    return "\"extras\": " + std::string(levels, '[') + std::string(levels, ']');
  };
  // The root object is level 1, so extras of kMaxJsonDepth - 1 arrays reach the limit exactly.
  std::string error;
  std::string text = withMember(w, nested(kMaxJsonDepth - 1));
  EXPECT_EQ(loadTriangles(w.writeGlbText("deep_limit", text), error), 2u) << error;
  text = withMember(w, nested(kMaxJsonDepth));
  expectRefused(w.writeGlbText("deep_glb", text), "nests deeper than 256 levels");
  expectRefused(writeText("deep_over.gltf", text), "nests deeper than 256 levels");
  // What crashed: a hundred thousand levels.
  text = withMember(w, nested(100'000));
  expectRefused(w.writeGlbText("very_deep", text), "nests deeper than");
  expectRefused(writeText("very_deep.gltf", text), "nests deeper than");
  // Brackets in a string are not nesting.
  text = withMember(w, "\"extras\": \"\\\"" + std::string(100'000, '[') + "\"");
  EXPECT_EQ(loadTriangles(w.writeGlbText("brackets_in_string", text), error), 2u) << error;
}

namespace {

// One node per entry of `children`, with those children; every node holds
// mesh 0, or only node `meshNode` when it is given.
void setNodes(nlohmann::json& j, const std::vector<std::vector<int>>& children, int meshNode = -1)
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
std::vector<std::vector<int>> chain(int count, bool twice)
{
  std::vector<std::vector<int>> children(static_cast<size_t>(count));
  for(int k = 0; k + 1 < count; ++k)
    children[size_t(k)] = twice ? std::vector<int>{k + 1, k + 1} : std::vector<int>{k + 1};
  return children;
}

}  // namespace

// The node graph must be a tree: a node listed twice as a child doubled its subtree per level, and
// the walk recursed with a depth limit of 256.
TEST(GltfHostile, NodeHierarchyIsATreeOfAnyDepth)
{
  GltfWriter w = twoTriangles();
  // Node 1 is a child of node 0 twice; node 2 a child of nodes 0 and 1.
  w.patch = [](nlohmann::json& j) { setNodes(j, {{1, 1}, {}}); };
  expectRefused(w.writeGlb("child_twice"), "node 1 has two parents (nodes 0 and 0)");
  w.patch = [](nlohmann::json& j) { setNodes(j, {{1, 2}, {2}, {}}); };
  expectRefused(w.writeGlb("two_parents"), "node 2 has two parents (nodes 0 and 1)");
  // The 1 KB file that exhausted memory: 40 levels, each child listed twice.
  w.patch = [](nlohmann::json& j) { setNodes(j, chain(40, true), 39); };
  expectRefused(w.writeGlb("exponential"), "has two parents");
  // A cycle, a root that is a child, a root listed twice, a child out of range.
  w.patch = [](nlohmann::json& j) { setNodes(j, {{1}, {0}}); };
  expectRefused(w.writeGlb("cycle"), "node 0 of scene 0 is a root but the child of node 1");
  w.patch = [](nlohmann::json& j) {
    setNodes(j, {{1}, {}});
    j["scenes"][0]["nodes"] = {0, 1};
  };
  expectRefused(w.writeGlb("root_child"), "node 1 of scene 0 is a root but the child of node 0");
  w.patch = [](nlohmann::json& j) { j["scenes"][0]["nodes"] = {0, 0}; };
  expectRefused(w.writeGlb("root_twice"), "node 0 of scene 0 is listed twice");
  w.patch = [](nlohmann::json& j) { j["nodes"][0]["children"] = {7}; };
  expectRefused(w.writeGlb("child_range"), "nodes[0].children[0] is 7, not an index of nodes (there are 1)");
  // Valid chains of 300 and 5000 nodes, the mesh at every level: a 2-triangle
  // mesh per node, each moved by one more unit in x.
  for(int depth : {300, 5000})
  {
    w.patch = [depth](nlohmann::json& j) {
      setNodes(j, chain(depth, false));
      for(auto& node : j["nodes"])
        node["translation"] = {1, 0, 0};
    };
    const GltfScene scene = loadGltf(w.writeGlb("chain"));
    ASSERT_EQ(scene.mesh.triangles.size(), size_t(2 * depth));
    // The deepest node's copy of vertex 0 is moved by depth units, in pre-order last.
    EXPECT_FLOAT_EQ(scene.mesh.positions[scene.mesh.positions.size() - 9][0], float(depth));
  }
}

// Instancing: the instanced triangle count is bounded before anything is allocated.
TEST(GltfHostile, InstancedTriangleCountIsBounded)
{
  // A strip of 1,000,002 u8 indices (1,000,000 triangles) instanced by
  // nodes: 101 instances pass kMaxSceneTriangles (100 would reach it).
  static_assert(kMaxSceneTriangles == 100'000'000);
  GltfWriter w = gridWriter();
  w.mode       = 5;
  w.setIndices<uint8_t>(std::vector<uint32_t>(1'000'002, 0), 5121);
  const auto instanced = [&w](int nodes) {
    w.patch = [nodes](nlohmann::json& j) {
      setNodes(j, std::vector<std::vector<int>>(size_t(nodes)));
      j["scenes"][0]["nodes"] = nlohmann::json::array();
      for(int k = 0; k < nodes; ++k)
        j["scenes"][0]["nodes"].push_back(k);
    };
    return w.writeGlb("instanced_" + std::to_string(nodes));
  };
  expectRefused(instanced(101), "more than 100000000 triangles (the loader's limit)");
  std::string error;
  EXPECT_EQ(loadTriangles(instanced(3), error), 3'000'000u) << error;
}

// Conformance: what glTF 2.0 says a loader must refuse.
TEST(GltfHostile, NonConformingFilesAreRefused)
{
  GltfWriter w = twoTriangles();
  w.patch      = [](nlohmann::json& j) { j["extensionsRequired"] = {"EXT_unknown_geometry"}; };
  expectRefused(w.writeGlb("ext_required"), "requires the extension EXT_unknown_geometry, which is not supported");
  // An extension that changes only materials is ignored, as materials are.
  w.patch = [](nlohmann::json& j) { j["extensionsRequired"] = {"KHR_materials_unlit"}; };
  std::string error;
  EXPECT_EQ(loadTriangles(w.writeGlb("ext_materials"), error), 2u) << error;
  // GLB version 1.
  {
    w.patch                = nullptr;
    const std::string path = w.writeGlb("glb_v1");
    std::fstream      f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(4);
    f.put(1);
    f.close();
    expectRefused(path, "GLB version 1 is not supported");
  }
  w.patch = [](nlohmann::json& j) { j["scene"] = 5; };
  expectRefused(w.writeGlb("scene_range"), "scene is 5, not an index of scenes (there are 1)");
  w.patch = [](nlohmann::json& j) { j["scene"] = -2; };
  expectRefused(w.writeGlb("scene_negative"), "scene is -2, not an index of scenes (there are 1)");
  w.patch = [](nlohmann::json& j) { j["nodes"][0]["mesh"] = -3; };
  expectRefused(w.writeGlb("mesh_negative"), "nodes[0].mesh is -3, not an index of meshes (there are 1)");
  w.patch = [](nlohmann::json& j) { j["nodes"][0]["mesh"] = 1; };
  expectRefused(w.writeGlb("mesh_range"), "nodes[0].mesh is 1, not an index of meshes (there are 1)");
  w.patch = [](nlohmann::json& j) { j["nodes"][0]["camera"] = 0; };
  expectRefused(w.writeGlb("camera_range"), "nodes[0].camera is 0, not an index of cameras (there are 0)");
  w.patch = [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["indices"] = -4; };
  expectRefused(w.writeGlb("indices_negative"),
                "meshes[0].primitives[0].indices is -4, not an index of accessors (there are 2)");
  w.patch = [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["indices"] = 9; };
  expectRefused(w.writeGlb("indices_range"), "meshes[0].primitives[0].indices is 9, not an index of accessors");
  w.patch = [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = -7; };
  expectRefused(w.writeGlb("position_negative"), "meshes[0].primitives[0].attributes.POSITION is -7, not an index");
  w.patch = [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["material"] = 2; };
  expectRefused(w.writeGlb("material_range"),
                "meshes[0].primitives[0].material is 2, not an index of materials (there are 0)");
  w.patch = [](nlohmann::json& j) { j["scenes"][0]["nodes"] = {-1}; };
  expectRefused(w.writeGlb("root_negative"), "scenes[0].nodes[0] is -1, not an index of nodes (there are 1)");
  w.patch = [](nlohmann::json& j) { j["nodes"][0]["children"] = {-5}; };
  expectRefused(w.writeGlb("child_negative"), "nodes[0].children[0] is -5, not an index of nodes (there are 1)");
  // Four indices (or, unindexed, four vertices) of TRIANGLES.
  w.patch = nullptr;
  w.setIndices<uint16_t>({0, 1, 4, 0}, 5123);
  expectRefused(w.writeGlb("four_indices"), "has 4 indices, not a multiple of 3 for TRIANGLES");
  w.indexComponent = 0;
  w.patch          = [](nlohmann::json& j) { j["accessors"][0]["count"] = 4; };
  expectRefused(w.writeGlb("four_vertices"), "has 4 vertices, not a multiple of 3 for TRIANGLES");
  // A stride of 4 for 12-byte positions: elements would overlap.
  w       = twoTriangles();
  w.patch = [](nlohmann::json& j) { j["bufferViews"][0]["byteStride"] = 4; };
  expectRefused(w.writeGlb("stride_small"), "buffer view 0 has a byteStride of 4, smaller than the 12-byte elements");
  w.patch = [](nlohmann::json& j) { j["bufferViews"][0]["byteStride"] = 12; };
  EXPECT_EQ(loadTriangles(w.writeGlb("stride_exact"), error), 2u) << error;
}

// tinygltf's gaps: an explicit -1 reference read as "absent", an
// index of 2^32 wrapped to 0 and a negative byteOffset read as 0 made hostile
// files load as other files. The raw JSON is checked first (gltf_references.hpp).
TEST(GltfHostile, RawIndexAndOffsetFieldsAreChecked)
{
  GltfWriter w       = twoTriangles();
  const auto refused = [&w](const std::string& name, std::function<void(nlohmann::json&)> patch,
                            const std::string& what) {
    w.patch = std::move(patch);
    expectRefused(w.writeGlb(name), what);
    expectRefused(w.writeGltf(name), what);  // the same check on a .gltf text
  };
  // An explicit -1: tinygltf made the mesh absent, the indices absent (an unindexed mesh).
  refused(
      "mesh_minus_one", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = -1; },
      "nodes[0].mesh is -1, not an index of meshes (there are 1)");
  refused(
      "indices_minus_one", [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["indices"] = -1; },
      "meshes[0].primitives[0].indices is -1, not an index of accessors (there are 2)");
  refused(
      "scene_minus_one", [](nlohmann::json& j) { j["scene"] = -1; },
      "scene is -1, not an index of scenes (there are 1)");
  // 2^32 and 2^32 + 1: tinygltf wrapped them to 0 and 1.
  refused(
      "mesh_2_32", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = uint64_t(1) << 32; },
      "nodes[0].mesh is 4294967296, not an index of meshes (there are 1)");
  refused(
      "position_2_32",
      [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = (uint64_t(1) << 32) + 1; },
      "meshes[0].primitives[0].attributes.POSITION is 4294967297, not an index of accessors (there are 2)");
  refused(
      "view_2_32", [](nlohmann::json& j) { j["accessors"][0]["bufferView"] = uint64_t(1) << 32; },
      "accessors[0].bufferView is 4294967296, not an index of bufferViews (there are 2)");
  refused(
      "buffer_2_32", [](nlohmann::json& j) { j["bufferViews"][0]["buffer"] = uint64_t(1) << 32; },
      "bufferViews[0].buffer is 4294967296, not an index of buffers (there are 1)");
  refused(
      "child_2_32", [](nlohmann::json& j) { j["nodes"][0]["children"] = {uint64_t(1) << 32}; },
      "nodes[0].children[0] is 4294967296, not an index of nodes (there are 1)");
  // Negative offsets and lengths: tinygltf read them as 0.
  refused(
      "view_offset_negative", [](nlohmann::json& j) { j["bufferViews"][0]["byteOffset"] = -4; },
      "bufferViews[0].byteOffset is -4, not in 0 to 4294967295 (4 GiB)");
  refused(
      "accessor_offset_negative", [](nlohmann::json& j) { j["accessors"][1]["byteOffset"] = -2; },
      "accessors[1].byteOffset is -2, not in 0 to 4294967295 (4 GiB)");
  refused(
      "count_negative", [](nlohmann::json& j) { j["accessors"][0]["count"] = -9; },
      "accessors[0].count is -9, not in 0 to 4294967295 (4 GiB)");
  refused(
      "length_negative", [](nlohmann::json& j) { j["buffers"][0]["byteLength"] = -1; },
      "buffers[0].byteLength is -1, not in 0 to 4294967295 (4 GiB)");
  refused(
      "stride_large", [](nlohmann::json& j) { j["bufferViews"][0]["byteStride"] = 256; },
      "bufferViews[0].byteStride is 256, not in 4 to 252");
  refused(
      "mode_range", [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["mode"] = 7; },
      "meshes[0].primitives[0].mode is 7, not in 0 to 6");
  // Not integers: a fraction, a number too large for 64 bits, a string, null.
  refused(
      "mesh_fraction", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = 0.5; }, "nodes[0].mesh is 0.5, not an integer");
  refused(
      "offset_huge", [](nlohmann::json& j) { j["bufferViews"][0]["byteOffset"] = 1e300; },
      "bufferViews[0].byteOffset is 1e+300, not an integer");
  refused(
      "mesh_string", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = "0"; }, "nodes[0].mesh is \"0\", not an integer");
  refused(
      "mesh_null", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = nullptr; }, "nodes[0].mesh is null, not an integer");
  // Arrays and objects of the wrong kind.
  refused(
      "nodes_object", [](nlohmann::json& j) { j["nodes"] = nlohmann::json::object(); }, "nodes is not an array");
  refused(
      "node_number", [](nlohmann::json& j) { j["nodes"][0] = 3; }, "nodes[0] is not an object");
  refused(
      "children_number", [](nlohmann::json& j) { j["nodes"][0]["children"] = 1; }, "nodes[0].children is not an array");
  // The valid file still loads, and large valid values pass the check.
  std::string error;
  w.patch = nullptr;
  EXPECT_EQ(loadTriangles(w.writeGlb("references_valid"), error), 2u) << error;
  EXPECT_EQ(loadTriangles(w.writeGltf("references_valid"), error), 2u) << error;
  EXPECT_NO_THROW(checkGltfReferences(R"({"bufferViews": [{"byteOffset": 4294967295, "byteStride": 252}]})"));
  // Not JSON at all is left to tinygltf's parser, which names the problem.
  EXPECT_NO_THROW(checkGltfReferences("{\"nodes\": ["));
}

// The file's kind comes from its bytes and its type, never from its
// name, and nothing blocks on a FIFO.
TEST(GltfHostile, FileKindsAreRecognised)
{
  const GltfWriter w = twoTriangles();
  std::string      error;
  // A GLB named .gltf and a JSON file named .GLB load as what they are.
  const fs::path glb = w.writeGlb("kind_glb");
  fs::copy_file(glb, scratch("kind_glb_named.gltf"), fs::copy_options::overwrite_existing);
  EXPECT_EQ(loadTriangles(scratch("kind_glb_named.gltf").string(), error), 2u) << error;
  const fs::path text = w.writeGltf("kind_text");
  fs::copy_file(text, scratch("kind_text_named.GLB"), fs::copy_options::overwrite_existing);
  EXPECT_EQ(loadTriangles(scratch("kind_text_named.GLB").string(), error), 2u) << error;
  // A directory, a FIFO and a device as the scene.
  fs::create_directories(scratch("scene_dir.glb"));
  expectRefused(scratch("scene_dir.glb").string(), "is a directory");
  const fs::path fifo = scratch("scene_fifo.glb");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectRefused(fifo.string(), "is a FIFO");
  expectRefused("/dev/zero", "is a device");
  // A directory and a FIFO as a buffer.
  GltfWriter d = w;
  d.uri        = "buffer_dir";
  fs::create_directories(scratch("buffer_dir"));
  expectRefused(d.writeGltf("buffer_dir_scene"), "buffer_dir: is a directory");
  GltfWriter f = w;
  f.uri        = "buffer_fifo.bin";
  fs::remove(scratch("buffer_fifo.bin"));
  ASSERT_EQ(::mkfifo(scratch("buffer_fifo.bin").c_str(), 0600), 0);
  // Were the FIFO opened, this writer would let the open return (with no
  // data) rather than hang the test.
  std::atomic<bool> done{false};
  std::thread       unblock([&] {
    while(!done)
    {
      const int fd = ::open(scratch("buffer_fifo.bin").c_str(), O_WRONLY | O_NONBLOCK);
      if(fd >= 0)
        ::close(fd);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  const std::string fifoScene = f.writeGltf("buffer_fifo_scene");
  EXPECT_EQ(loadTriangles(fifoScene, error), size_t(-1));
  done = true;
  unblock.join();
  EXPECT_EQ(error.rfind(fifoScene + ": cannot read ", 0), 0u) << error;
  EXPECT_NE(error.find("buffer_fifo.bin: is a FIFO"), std::string::npos) << error;
  EXPECT_EQ(error.find("File read error"), std::string::npos) << "tinygltf's wording: " << error;
  // An empty file says so, in our words rather than the JSON parser's.
  {
    std::ofstream(scratch("empty.gltf"));
  }
  expectRefused(scratch("empty.gltf").string(), "is empty, not a glTF file");
}
