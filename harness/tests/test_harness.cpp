// The harness: hit agreement of the three structures, deterministic visit
// counts, known answers, glTF loading and its failures, .clu files, and a run
// end to end.
#include "embree_layer.hpp"
#include "images.hpp"
#include "methods.hpp"
#include "run.hpp"
#include "tracing.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace clusterlab;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name)
{
  const fs::path p = fs::temp_directory_path() / ("clusterlab_test_" + std::to_string(::getpid())) / name;
  fs::create_directories(p.parent_path());
  return p;
}

std::string sharedScene(const std::string& name)
{
  const std::string path = std::string(CLUSTERLAB_SOURCE_DIR) + "/../shared/scenes/" + name + ".glb";
  return fs::exists(path) ? path : std::string();
}

TraceSettings smallTrace(uint32_t size = 96)
{
  TraceSettings s;
  s.width = size, s.height = size * 3 / 4, s.aoSamples = 4;
  return s;
}

// Two quads (4 triangles) far apart on x: quad A at x in [0, 1], quad B at
// x in [100, 101], both facing +z at z = 0.
TriangleMesh twoQuads()
{
  TriangleMesh m;
  for(float x0 : {0.0f, 100.0f})
  {
    const uint32_t b = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {{x0, 0, 0}, {x0 + 1, 0, 0}, {x0 + 1, 1, 0}, {x0, 1, 0}});
    m.triangles.push_back({b, b + 1, b + 2});
    m.triangles.push_back({b, b + 2, b + 3});
  }
  return m;
}

}  // namespace

TEST(Structures, HitsAgreeOnBuiltinScenes)
{
  // runClusterlab() checks every primary ray of flat against two-level and
  // counting and throws on any disagreement; each scene and method must pass.
  for(const BuiltinScene& scene : builtinScenes())
  {
    SCOPED_TRACE(scene.name);
    RunOptions o;
    o.scene     = scene.name;
    o.triangles = 30000;
    o.methods   = {"clusterlib", "morton", "index", "random", "meshopt"};
    o.trace     = smallTrace();
    o.views     = 3;
    o.images    = false;
    o.out       = scratch(std::string("agree_") + scene.name).string();
    ASSERT_NO_THROW(runClusterlab(o));
    std::ifstream in(fs::path(o.out) / "run.json");
    const auto    run = nlohmann::json::parse(in);
    for(const auto& m : run["methods"])
      EXPECT_EQ(m["hit_agreement"].get<double>(), 1.0) << m["method"];
  }
}

TEST(Structures, HitsAgreeWithPackets)
{
  // Packets of 4 (primary and AO) give the same hits as single rays.
  RunOptions o;
  o.scene         = "city";
  o.triangles     = 30000;
  o.methods       = {"clusterlib", "morton"};
  o.trace         = smallTrace(90);
  o.trace.packets = true;
  o.images        = false;
  o.out           = scratch("agree_packets").string();
  ASSERT_NO_THROW(runClusterlab(o));
  RunOptions single    = o;
  single.trace.packets = false;
  single.out           = scratch("agree_single").string();
  ASSERT_NO_THROW(runClusterlab(single));
  std::ifstream a(fs::path(o.out) / "run.json"), b(fs::path(single.out) / "run.json");
  const auto    ra = nlohmann::json::parse(a), rb = nlohmann::json::parse(b);
  for(size_t m = 0; m < ra["methods"].size(); ++m)
  {
    EXPECT_EQ(ra["methods"][m]["hit_agreement"].get<double>(), 1.0);
    EXPECT_EQ(ra["methods"][m]["mean_ao_two_level"], rb["methods"][m]["mean_ao_two_level"]);
    EXPECT_EQ(ra["methods"][m]["mean_ao_flat"], rb["methods"][m]["mean_ao_flat"]);
  }
}

TEST(Structures, HitsAgreeOnSharedScenes)
{
  int ran = 0;
  for(const std::string name : {"bunny", "torcs_forza", "kicad_samtec_fmc"})
  {
    const std::string path = sharedScene(name);
    if(path.empty())
      continue;
    ++ran;
    SCOPED_TRACE(name);
    RunOptions o;
    o.scene   = path;
    o.methods = {"clusterlib", "morton"};
    o.trace   = smallTrace(128);
    o.images  = false;
    o.out     = scratch("agree_" + name).string();
    ASSERT_NO_THROW(runClusterlab(o));
  }
  if(ran == 0)
    GTEST_SKIP() << "no scenes in ../shared/scenes";
}

TEST(Structures, VisitsAreDeterministicAcrossThreadsAndRuns)
{
  const TriangleMesh    mesh       = makeFoliage(20000);
  const ClusterItems    items      = triangleItems(mesh);
  const Bounds          bounds     = meshBounds(mesh);
  double                seconds    = 0;
  const Clustering      clustering = makeClustering("clusterlib", mesh, items, ClusterSettings{}, true, seconds);
  const Camera          camera     = automaticViews(bounds, 1)[0];
  std::vector<uint32_t> reference;
  for(int threads : {1, 2, 1, 2})
  {
    EmbreeDevice        device(threads);
    ClusteredStructures structures(device, mesh, clustering, threads > 1);
    TraceSettings       s   = smallTrace(80);
    s.threads               = threads;
    const VisitView       v = countVisits(structures, camera, 0, bounds, s);
    std::vector<uint32_t> all(v.primaryVisits);
    all.insert(all.end(), v.aoVisits.begin(), v.aoVisits.end());
    if(reference.empty())
      reference = all;
    else
      EXPECT_EQ(all, reference) << threads << " threads";
  }
  uint64_t total = 0;
  for(uint32_t x : reference)
    total += x;
  EXPECT_GT(total, 0u);
}

TEST(Structures, KnownVisitCounts)
{
  // Two clusters (one per quad). A camera at (0.5, 0.5, 2) looking down -z
  // with a narrow field of view sees only quad A: every primary ray hits it
  // after entering exactly one cluster box, B's box is never entered.
  const TriangleMesh  mesh = twoQuads();
  Clustering          clustering{"test", {{0, 2}, {2, 2}}, {0, 1, 2, 3}};
  EmbreeDevice        device(1);
  ClusteredStructures structures(device, mesh, clustering, false);
  Camera              camera;
  camera.position   = {0.5f, 0.5f, 2.0f};
  camera.forward    = {0, 0, -1};
  camera.yfov       = 0.2f;
  TraceSettings s   = smallTrace(32);
  s.aoSamples       = 0;
  const VisitView v = countVisits(structures, camera, 0, meshBounds(mesh), s);
  for(size_t p = 0; p < v.primaryVisits.size(); ++p)
  {
    ASSERT_NE(v.primary.hits[p].triangle, kNoHit);
    EXPECT_LT(v.primary.hits[p].triangle, 2u);
    EXPECT_EQ(v.primaryVisits[p], 1u);
  }
  // A ray that misses everything visits no cluster.
  const float origin[3]{50, 50, 2}, away[3]{0, 0, 1};
  uint32_t    visits = 7;
  const Hit   miss   = intersect(structures.countingTarget(), origin, away, 1e30f, &visits);
  EXPECT_EQ(miss.triangle, kNoHit);
  EXPECT_EQ(visits, 0u);
  // And between the quads, straight down: no box contains x = 50.
  const float down[3]{0, 0, -1};
  EXPECT_EQ(intersect(structures.countingTarget(), origin, down, 1e30f, &visits).triangle, kNoHit);
  EXPECT_EQ(visits, 0u);
}

namespace {

// A minimal glTF writer for the loader tests: one buffer of positions and
// optional indices, one mesh, one node.
struct GltfWriter
{
  std::vector<float>         positions;
  std::vector<unsigned char> indexBytes;
  int                        indexComponent = 0;  // 5121, 5123, 5125 or 0 for none
  size_t                     indexCount     = 0;
  int                        mode           = 4;
  std::string                nodeExtra;       // e.g. a transform
  std::string                primitiveExtra;  // e.g. an extension
  std::string                uri;             // external buffer name (empty: data in .bin beside)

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
  std::string writeGlb(const std::string& name) const
  {
    const auto  data = bin();
    std::string text = json(data.size()).dump();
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

size_t loadTriangles(const std::string& path, std::string& error)
{
  TriangleMesh mesh;
  return loadGltf(path, mesh, error) ? mesh.triangles.size() : size_t(-1);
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
  w.mode = 0;
  EXPECT_EQ(loadTriangles(w.writeGltf("points"), error), 0u) << error;
}

TEST(Gltf, NodeTransformsAreApplied)
{
  GltfWriter w = gridWriter();
  w.setIndices<uint16_t>({0, 1, 4}, 5123);
  w.nodeExtra = ", \"translation\": [10, 0, 0], \"scale\": [2, 2, 2]";
  TriangleMesh mesh;
  std::string  error;
  ASSERT_TRUE(loadGltf(w.writeGlb("transform"), mesh, error)) << error;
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

  // Missing file.
  EXPECT_EQ(loadTriangles(scratch("missing.glb").string(), error), size_t(-1));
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

TEST(CluFiles, RoundTripAndBadFiles)
{
  const TriangleMesh mesh  = makeCity(5000);
  const ClusterItems items = triangleItems(mesh);
  double             s     = 0;
  const Clustering   c     = makeClustering("morton", mesh, items, ClusterSettings{}, true, s);
  const std::string  path  = scratch("c.clu").string();
  writeClu(path, c);
  const Clustering back = readClu(path, uint32_t(mesh.triangles.size()));
  EXPECT_EQ(back.items, c.items);
  ASSERT_EQ(back.ranges.size(), c.ranges.size());
  EXPECT_THROW(readClu(path, uint32_t(mesh.triangles.size()) + 1), std::runtime_error);
  // Truncated, and a duplicated triangle.
  std::ifstream in(path, std::ios::binary);
  std::string   bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(scratch("t.clu"), std::ios::binary) << bytes.substr(0, bytes.size() - 4);
  EXPECT_THROW(readClu(scratch("t.clu").string(), uint32_t(mesh.triangles.size())), std::runtime_error);
  std::string dup = bytes;
  std::memcpy(&dup[dup.size() - 4], &dup[dup.size() - 8], 4);
  std::ofstream(scratch("d.clu"), std::ios::binary) << dup;
  EXPECT_THROW(readClu(scratch("d.clu").string(), uint32_t(mesh.triangles.size())), std::runtime_error);
}

TEST(EndToEnd, RunWritesEveryDocumentedField)
{
  RunOptions o;
  o.scene          = "spheres";
  o.triangles      = 20000;
  o.methods        = {"clusterlib", "morton", "flat"};
  o.trace          = smallTrace(120);
  o.out            = scratch("end_to_end").string();
  o.exportClusters = scratch("end_to_end_clu").string();
  ASSERT_NO_THROW(runClusterlab(o));
  std::ifstream in(fs::path(o.out) / "run.json");
  const auto    run = nlohmann::json::parse(in);
  for(const char* key : {"schema_version", "scene", "environment", "command_line", "methods", "settings", "flat"})
    EXPECT_TRUE(run.contains(key)) << key;
  for(const char* key : {"name", "triangles", "bounds"})
    EXPECT_TRUE(run["scene"].contains(key)) << key;
  for(const char* key : {"cpu", "threads", "embree_version", "compiler", "git_commit"})
    EXPECT_TRUE(run["environment"].contains(key)) << key;
  ASSERT_EQ(run["methods"].size(), 3u);
  for(const auto& m : run["methods"])
    for(const char* key : {"method", "config", "cluster_count", "fill", "sa_ratio", "overlap_ratio", "sah_cost_ratio",
                           "visits_per_primary_ray", "visits_per_ao_ray", "primary_mrays_flat",
                           "primary_mrays_two_level", "ao_mrays_flat", "ao_mrays_two_level", "hit_agreement", "build"})
      EXPECT_TRUE(m.contains(key)) << m["method"] << " " << key;
  EXPECT_GT(run["methods"][0]["cluster_count"].get<int>(), 0);
  EXPECT_GT(run["methods"][0]["visits_per_primary_ray"].get<double>(), 0.0);
  for(const char* image :
      {"ao.png", "clusterlib_clusters.png", "clusterlib_visits.png", "clusterlib_time.png", "comparison.png"})
  {
    uint32_t w = 0, h = 0;
    bool     varies = false;
    ASSERT_TRUE(readImageInfo((fs::path(o.out) / image).string(), w, h, varies)) << image;
    EXPECT_TRUE(varies) << image << " is constant";
    if(std::string(image) == "ao.png" || std::string(image) == "clusterlib_clusters.png")
    {
      EXPECT_EQ(w, 120u);
      EXPECT_EQ(h, 90u);
    }
  }
  EXPECT_TRUE(fs::exists(fs::path(o.exportClusters) / "clusterlib.clu"));
  // The exported clustering evaluates again through --clusters, with the same
  // cluster count.
  RunOptions again     = o;
  again.clustersFile   = (fs::path(o.exportClusters) / "clusterlib.clu").string();
  again.exportClusters = "";
  again.images         = false;
  again.out            = scratch("end_to_end_again").string();
  ASSERT_NO_THROW(runClusterlab(again));
  std::ifstream in2(fs::path(again.out) / "run.json");
  const auto    run2 = nlohmann::json::parse(in2);
  EXPECT_EQ(run2["methods"][0]["cluster_count"], run["methods"][0]["cluster_count"]);
  EXPECT_EQ(run2["methods"][0]["visits_per_primary_ray"], run["methods"][0]["visits_per_primary_ray"]);
}

TEST(EndToEnd, BadSceneIsAClearError)
{
  RunOptions o;
  o.scene = "no-such-scene";
  o.out   = scratch("bad").string();
  try
  {
    runClusterlab(o);
    FAIL() << "expected an error";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("no-such-scene"), std::string::npos);
  }
}
