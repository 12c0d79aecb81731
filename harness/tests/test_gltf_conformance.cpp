// glTF files that break the format: what glTF 2.0 says a loader must
// refuse, references and offsets tinygltf would misread, and files that are
// not what their name says.
#include "gltf_test_files.hpp"

#include <gtest/gtest.h>

using namespace clusterlab;
using namespace clusterlab::test;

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
