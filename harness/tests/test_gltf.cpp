// glTF loading: every layout, node transforms, and one clear error for each
// kind of broken file.
#include "gltf_test_files.hpp"

#include <gtest/gtest.h>

using namespace clusterlab;
using namespace clusterlab::test;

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
