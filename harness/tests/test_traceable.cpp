// Scenes Embree cannot trace (coordinates beyond its range, no extent, no
// area) are refused before anything is built, and the bounds come from the
// vertices the triangles use.
#include "measure/stages.hpp"
#include "test_support.hpp"
#include "trace/traceable_scene.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

using namespace clusterlab;
using namespace clusterlab::test;

namespace {

LoadedScene loaded(TriangleMesh mesh, std::vector<Camera> cameras = {})
{
  LoadedScene s;
  s.name    = "hostile";
  s.source  = "hostile.glb";
  s.mesh    = std::move(mesh);
  s.cameras = std::move(cameras);
  return s;
}

// The one-line reason traceableScene gives, or "" when it accepts the scene.
std::string refusal(const LoadedScene& scene, RunOptions options = {})
{
  try
  {
    traceableScene(scene, options.viewRequest());
    return "";
  }
  catch(const std::runtime_error& e)
  {
    return e.what();
  }
}

std::string base64(const std::vector<unsigned char>& bytes)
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

// A .gltf of `mesh`, its buffer inline, every position written whether used or not.
std::string writeGltf(const std::string& name, const TriangleMesh& mesh)
{
  std::vector<unsigned char> bin(mesh.positions.size() * 12 + mesh.triangles.size() * 12);
  std::memcpy(bin.data(), mesh.positions.data(), mesh.positions.size() * 12);
  std::memcpy(bin.data() + mesh.positions.size() * 12, mesh.triangles.data(), mesh.triangles.size() * 12);
  const size_t   p = mesh.positions.size() * 12, i = mesh.triangles.size() * 12;
  nlohmann::json j;
  j["asset"]       = {{"version", "2.0"}};
  j["scenes"]      = {{{"nodes", {0}}}};
  j["nodes"]       = {{{"mesh", 0}}};
  j["buffers"]     = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
  j["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", p}},
                      {{"buffer", 0}, {"byteOffset", p}, {"byteLength", i}}};
  j["accessors"]   = {
        {{"bufferView", 0}, {"componentType", 5126}, {"count", mesh.positions.size()}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5125}, {"count", mesh.triangles.size() * 3}, {"type", "SCALAR"}}};
  j["meshes"]                      = {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}};
  const std::filesystem::path path = scratch(name + ".gltf");
  std::ofstream(path) << j.dump();
  return path.string();
}

}  // namespace

TEST(Traceable, BoundsComeFromReferencedVerticesOnly)
{
  // Two quads and one unreferenced vertex far away: the cameras were placed
  // for the far vertex, beyond where Embree traces, and the run aborted.
  TriangleMesh mesh = twoQuads();
  mesh.positions.push_back({1e20f, -1e20f, 0});
  RunOptions o;
  o.scene                    = writeGltf("unreferenced_far", mesh);
  o.trace                    = smallTrace(32);
  const PreparedScene scene  = prepareScene(o);
  const Bounds&       bounds = scene.bounds;
  EXPECT_EQ(bounds.lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(bounds.hi, (Vec3{101, 1, 0}));
  for(const Camera& c : scene.views)
    EXPECT_LT(std::fabs(c.position[0]), 1000.0f);
}

TEST(Traceable, UntraceableScenesAreRefused)
{
  EXPECT_EQ(refusal(loaded(twoQuads())), "");
  // A referenced vertex beyond the limit, and coordinates near 1e30 (whose
  // triangles Embree drops, every ray then missing).
  EXPECT_EQ(refusal(loaded(twoQuads(0.0f, 2e18f))),
            "hostile.glb: a vertex lies at (2e+18, 0, 0), beyond +-1e+18, where Embree cannot trace");
  TriangleMesh huge = twoQuads();
  for(Vec3& p : huge.positions)
    p = {p[0] * 1e30f, p[1] * 1e30f, 1e30f};
  EXPECT_NE(refusal(loaded(huge)).find("beyond +-1e+18"), std::string::npos);
  // Zero extent: every vertex at one point.
  TriangleMesh point = twoQuads();
  for(Vec3& p : point.positions)
    p = {3, 4, 5};
  EXPECT_EQ(refusal(loaded(point)),
            "hostile.glb: every triangle lies at the one point (3, 4, 5): the scene has zero extent");
  // Every triangle degenerate: collinear corners, and repeated indices.
  TriangleMesh line = twoQuads();
  for(Vec3& p : line.positions)
    p = {p[0], 0, 0};
  EXPECT_EQ(refusal(loaded(line)), "hostile.glb: every triangle has zero area: there is no surface to trace");
  TriangleMesh repeated = twoQuads();
  for(Tri& t : repeated.triangles)
    t[2] = t[1];
  EXPECT_NE(refusal(loaded(repeated)).find("zero area"), std::string::npos);
  // One good triangle is enough.
  repeated.triangles[3] = twoQuads().triangles[3];
  EXPECT_EQ(refusal(loaded(repeated)), "");
  // No triangles.
  TriangleMesh none = twoQuads();
  none.triangles.clear();
  EXPECT_EQ(refusal(loaded(none)), "hostile.glb: no triangles to trace");
}

TEST(Traceable, CamerasMustBeTraceable)
{
  Camera far;
  far.position = {0, 0, 5e18f};
  EXPECT_EQ(refusal(loaded(twoQuads(), {far})),
            "hostile.glb: a camera of the file lies at (0, 0, 5e+18), beyond +-1e+18, where Embree cannot trace");
  Camera nan;
  nan.target = {std::numeric_limits<float>::quiet_NaN(), 0, -1};
  EXPECT_EQ(refusal(loaded(twoQuads(), {nan})),
            "hostile.glb: a camera of the file has no usable direction or field of view");
  Camera flat;
  flat.yfov = 0;
  EXPECT_NE(refusal(loaded(twoQuads(), {flat})).find("no usable direction"), std::string::npos);
  // Every camera of the file is used, so a far second one is refused too;
  // --views asks for automatic views instead, and the file's are not used.
  Camera near;
  near.position = {0, 0, 10};
  EXPECT_NE(refusal(loaded(twoQuads(), {near, far})).find("a camera of the file lies at"), std::string::npos);
  RunOptions automatic;
  automatic.viewsGiven = true;
  EXPECT_EQ(refusal(loaded(twoQuads(), {near, far}), automatic), "");
  // A --camera is checked as the file's are, and replaces them.
  RunOptions given;
  given.cameras = {near};
  EXPECT_EQ(refusal(loaded(twoQuads(), {far}), given), "");
  given.cameras = {far};
  EXPECT_NE(refusal(loaded(twoQuads()), given).find("a --camera lies at"), std::string::npos);
  // The automatic views of a scene that fits, but whose framing would put
  // the eye beyond the limit: 1e17 wide at 1:16384.
  TriangleMesh wide = twoQuads();
  for(Vec3& p : wide.positions)
    p[0] *= 1e15f;
  RunOptions tall;
  tall.trace.width  = 1;
  tall.trace.height = 16384;
  EXPECT_EQ(refusal(loaded(wide)), "");
  EXPECT_NE(refusal(loaded(wide), tall).find("an automatic view lies at"), std::string::npos);
}
