// Hostile glTF files the loader refuses before they cost it: sizes that
// wrap, JSON nested deep enough to exhaust a recursive parser, node graphs
// that are not trees, instancing beyond the triangle limit.
#include "gltf_test_files.hpp"

#include <gtest/gtest.h>

using namespace clusterlab;
using namespace clusterlab::test;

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
