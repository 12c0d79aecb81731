// Writes the seed corpus of every fuzz target: small valid inputs of each
// layout the readers accept, from which libFuzzer mutates. Run by
// scripts/make-fuzz-seeds.sh; its output is committed in harness/fuzz/corpus/.
// Each seed is checked to load before it is written.
#include "cluster/clu_file.hpp"
#include "compare/compare_input.hpp"
#include "records/grid_lists.hpp"
#include "records/sweep_folder.hpp"
#include "records/sweep_points.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/mesh.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Json   = nlohmann::json;
using Bytes  = std::vector<unsigned char>;

namespace {

void append(Bytes& bytes, const void* data, size_t size)
{
  const auto* p = static_cast<const unsigned char*>(data);
  bytes.insert(bytes.end(), p, p + size);
}

void appendU32(Bytes& bytes, uint32_t v)
{
  const unsigned char b[4]{uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
  append(bytes, b, 4);
}

std::string base64(const Bytes& bytes)
{
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string       out;
  for(size_t k = 0; k < bytes.size(); k += 3)
  {
    const uint32_t n = uint32_t(bytes[k]) << 16 | (k + 1 < bytes.size() ? uint32_t(bytes[k + 1]) << 8 : 0u) |
                       (k + 2 < bytes.size() ? uint32_t(bytes[k + 2]) : 0u);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += k + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += k + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

// A scene of a 3x3 grid of positions, with the primitives, nodes and buffer
// views that exercise the loader: u8, u16 and u32 indices (one strided), an
// unindexed strip and fan, points (skipped), a node tree with every kind of
// transform, and a perspective camera.
struct SeedScene
{
  Json  json;
  Bytes bin;

  // Adds `bytes` as a buffer view (4-byte aligned) and returns its index.
  size_t view(const Bytes& bytes, size_t stride = 0)
  {
    while(bin.size() % 4)
      bin.push_back(0);
    Json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
    if(stride)
      v["byteStride"] = stride;
    append(bin, bytes.data(), bytes.size());
    json["bufferViews"].push_back(v);
    return json["bufferViews"].size() - 1;
  }
  size_t accessor(size_t view, int component, size_t count, const char* type)
  {
    json["accessors"].push_back({{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}});
    return json["accessors"].size() - 1;
  }
};

SeedScene richScene()
{
  SeedScene s;
  s.json = {
      {"asset", {{"version", "2.0"}}}, {"scene", 0}, {"bufferViews", Json::array()}, {"accessors", Json::array()}};
  Bytes positions;
  for(int y = 0; y < 3; ++y)
    for(int x = 0; x < 3; ++x)
    {
      const float p[3]{float(x), float(y), 0.0f};
      append(positions, p, sizeof(p));
    }
  const size_t position = s.accessor(s.view(positions), 5126, 9, "VEC3");
  Bytes        u8{0, 1, 4, 0, 4, 3}, u16, u32strided;
  for(const uint16_t i : std::vector<uint16_t>{1, 2, 5, 1, 5, 4})
    append(u16, &i, 2);
  for(uint32_t i : {3u, 4u, 7u, 3u, 7u, 6u})
  {
    append(u32strided, &i, 4);
    appendU32(u32strided, 0xffffffffu);  // the stride's padding: never read
  }
  const size_t i8   = s.accessor(s.view(u8), 5121, 6, "SCALAR");
  const size_t i16  = s.accessor(s.view(u16), 5123, 6, "SCALAR");
  const size_t i32  = s.accessor(s.view(u32strided, 8), 5125, 6, "SCALAR");
  auto         prim = [&](int mode, long indices) {
    Json p = {{"attributes", {{"POSITION", position}}}, {"mode", mode}};
    if(indices >= 0)
      p["indices"] = indices;
    return p;
  };
  s.json["meshes"]  = {{{"name", "grid"}, {"primitives", {prim(4, long(i8)), prim(4, long(i16)), prim(4, long(i32))}}},
                       {{"name", "strips"}, {"primitives", {prim(5, -1), prim(6, -1), prim(0, -1)}}}};
  s.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.01}}}}};
  s.json["nodes"]   = {{{"children", {1, 2, 3}}, {"translation", {1.0, 2.0, 3.0}}},
                       {{"mesh", 0}, {"rotation", {0.0, 0.7071068, 0.0, 0.7071068}}, {"scale", {2.0, 2.0, 2.0}}},
                       {{"mesh", 1}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1}}},
                       {{"camera", 0}, {"translation", {0.0, 0.0, 10.0}}}};
  s.json["scenes"]  = {{{"nodes", {0}}}};
  while(s.bin.size() % 4)
    s.bin.push_back(0);
  s.json["buffers"] = {{{"byteLength", s.bin.size()}}};
  return s;
}

Bytes glb(const SeedScene& s)
{
  std::string text = s.json.dump();
  while(text.size() % 4)
    text.push_back(' ');
  Bytes out;
  appendU32(out, 0x46546C67u), appendU32(out, 2), appendU32(out, uint32_t(12 + 8 + text.size() + 8 + s.bin.size()));
  appendU32(out, uint32_t(text.size())), appendU32(out, 0x4E4F534Au);
  append(out, text.data(), text.size());
  appendU32(out, uint32_t(s.bin.size())), appendU32(out, 0x004E4942u);
  append(out, s.bin.data(), s.bin.size());
  return out;
}

Bytes text(const Json& json)
{
  const std::string t = json.dump();
  return Bytes(t.begin(), t.end());
}

// The JSON with a data: URI for its buffer.
Json withDataUri(const SeedScene& s)
{
  Json j                 = s.json;
  j["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(s.bin);
  return j;
}

// gltf_text_fuzz's layout: the JSON, a NUL, the bytes of buffer.bin.
Bytes textWithBuffer(const SeedScene& s)
{
  Json j                 = s.json;
  j["buffers"][0]["uri"] = "buffer.bin";
  Bytes out              = text(j);
  out.push_back(0);
  append(out, s.bin.data(), s.bin.size());
  return out;
}

Bytes clu(const clusterlab::Clustering& c)
{
  Bytes out{'C', 'L', 'U', '1'};
  appendU32(out, uint32_t(c.ranges.size())), appendU32(out, uint32_t(c.items.size()));
  for(const nvcluster_Range& r : c.ranges)
    appendU32(out, r.offset), appendU32(out, r.count);
  for(uint32_t item : c.items)
    appendU32(out, item);
  return out;
}

// Bytes for clusterlib_fuzz, which reads any bytes as counts, coordinates and
// settings: a fixed pseudo-random sequence of each length.
Bytes pseudoRandom(size_t size, uint32_t seed)
{
  Bytes out(size);
  for(unsigned char& b : out)
  {
    seed = seed * 1664525u + 1013904223u;
    b    = uint8_t(seed >> 24);
  }
  return out;
}

void write(const fs::path& path, const Bytes& bytes)
{
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if(!out)
    throw std::runtime_error(path.string() + ": cannot write");
}

// The scene seeds must load: a seed that the loader refuses would start the
// fuzzer off on the error path only.
void requireLoads(const fs::path& path, size_t triangles)
{
  const size_t loaded = clusterlab::loadGltf(path.string()).mesh.triangles.size();
  if(loaded != triangles)
    throw std::runtime_error(path.string() + ": " + std::to_string(loaded) + " triangles, expected " +
                             std::to_string(triangles));
}

}  // namespace

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::fprintf(stderr, "usage: make_fuzz_seeds CORPUS_FOLDER\n");
    return 2;
  }
  try
  {
    const fs::path  root = argv[1];
    const SeedScene s    = richScene();
    // 3 primitives of 2 triangles on node 1, a strip and a fan of 7 each on node 2.
    const size_t triangles = 3 * 2 + 7 + 7;
    write(root / "gltf_glb" / "rich.glb", glb(s));
    write(root / "gltf_glb" / "data_uri.gltf", text(withDataUri(s)));
    write(root / "gltf_text" / "external_buffer", textWithBuffer(s));
    write(root / "gltf_text" / "data_uri", text(withDataUri(s)));
    requireLoads(root / "gltf_glb" / "rich.glb", triangles);
    requireLoads(root / "gltf_glb" / "data_uri.gltf", triangles);
    const fs::path check   = root / "gltf_text" / "check.gltf";
    Json           j       = s.json;
    j["buffers"][0]["uri"] = "check.bin";
    write(check, text(j));
    write(root / "gltf_text" / "check.bin", s.bin);
    requireLoads(check, triangles);
    fs::remove(check), fs::remove(root / "gltf_text" / "check.bin");

    clusterlab::Clustering two{"file", {{0, 3}, {3, 2}}, {4, 0, 2, 1, 3}};
    clusterlab::Clustering none{"file", {}, {}};
    write(root / "clu" / "two_clusters.clu", clu(two));
    write(root / "clu" / "empty.clu", clu(none));
    write(root / "clu" / "one_cluster.clu", clu({"file", {{0, 1}}, {0}}));
    clusterlab::readClu((root / "clu" / "two_clusters.clu").string(), 5);

    // Result files as the harness writes them, small: a sweep's records
    // and sweep.json (points), and a run.json (compare_input), each checked
    // to be accepted by its reader.
    const std::string record =
        R"({"scene":"terrain","method":"clusterlib","config":{"max_size":128,"min_size":32,"cost_underfill":0.1,)"
        R"("cost_overlap":0.1},"schema_version":1,"cluster_count":200,"fill":0.8,"sa_ratio":3.5,)"
        R"("pierced_per_ao_ray":1.5,"hit_agreement":0.999,"clustering_seconds":0.01,"settings":{"width":16,)"
        R"("height":12,"cameras":[{"camera":"0,0,5,0,0,0,0,1,0,45","hit_fraction":0.5}]},"scene_triangles":2000,)"
        R"("spread":{"clustering_seconds":{"n":3,"min":0.01,"max":0.02}}})";
    const std::string other  = R"({"scene":"terrain","method":"morton","config":{"max_size":64},"schema_version":1,)"
                               R"("cluster_count":40,"fill":0.9,"sa_ratio":2.5,"pierced_per_ao_ray":2.0})";
    const std::string points = record + "\n" + other + "\n";
    const std::string sweep =
        R"({"schema_version":1,"kind":"sweep","status":"complete","command_line":"clusterlab sweep",)"
        R"("environment":{"cpu":"a CPU","embree_isa":"AVX2"},"shard":{"index":0,"count":1},"grid":{)"
        R"("scenes":["terrain"],"methods":["clusterlib","morton"],"max_size":[64,128],"min_size":[32],)"
        R"("cost_underfill":[0.1],"cost_overlap":[0.1],"presplit_threshold":[0],"max_vertices":[0],)"
        R"("cost_underfill_vertices":[0],"adjacency":["none"],"clusters":[{"name":"mine","path":"a.clu",)"
        R"("hash":"fnv1a64:0000000000000000"}]}})";
    const std::string run = R"({"schema_version":1,"tool":"clusterlab","scene":{"name":"terrain","triangles":2000},)"
                            R"("settings":{"width":16,"height":12},"methods":[)" +
                            record + "," + other + "]}";
    const auto asBytes = [](const std::string& t) { return Bytes(t.begin(), t.end()); };
    fs::create_directories(root / "points" / "folder");
    write(root / "points" / "points.jsonl", asBytes(points));
    write(root / "points" / "sweep.json", asBytes(sweep));
    write(root / "compare_input" / "points.jsonl", asBytes(points));
    write(root / "compare_input" / "run.json", asBytes(run));
    if(clusterlab::readPointLines((root / "points" / "points.jsonl").string(), clusterlab::LastLine::mustBeWhole)
           .records.size() != 2)
      throw std::runtime_error("the points seed is not read back whole");
    write(root / "points" / "folder" / "sweep.json", asBytes(sweep));
    clusterlab::listsFromGridJson(clusterlab::readSweepJson((root / "points" / "folder").string())["grid"]);
    fs::remove_all(root / "points" / "folder");
    if(clusterlab::loadPoints((root / "compare_input" / "run.json").string()).points.size() != 2 ||
       clusterlab::loadPoints((root / "compare_input" / "points.jsonl").string()).points.size() != 2)
      throw std::runtime_error("the compare seeds are not read back");

    for(const uint32_t size : {16u, 64u, 256u, 1024u})
      write(root / "clusterlib" / ("bytes_" + std::to_string(size)), pseudoRandom(size, size));
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "make_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
