// Built-in procedural scenes. Each is deterministic (a fixed-seed generator)
// and takes a triangle budget; the triangle order is the generation order.
#include "scene/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace clusterlab {
namespace {

constexpr float kPi = 3.14159265358979f;

void addQuad(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const uint32_t base = uint32_t(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {a, b, c, d});
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
}

// An axis-aligned box as 12 triangles (faces outward).
void addBox(TriangleMesh& mesh, const Vec3& lo, const Vec3& hi)
{
  const float x0 = lo[0], y0 = lo[1], z0 = lo[2], x1 = hi[0], y1 = hi[1], z1 = hi[2];
  addQuad(mesh, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1});  // +z
  addQuad(mesh, {x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0});  // -z
  addQuad(mesh, {x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1});  // +x
  addQuad(mesh, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0});  // -x
  addQuad(mesh, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0});  // +y
  addQuad(mesh, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1});  // -y
}

// A UV sphere of about `triangles` triangles.
void addSphere(TriangleMesh& mesh, const Vec3& centre, float radius, uint32_t triangles)
{
  const uint32_t rings    = std::max(3u, uint32_t(std::sqrt(float(triangles) / 4.0f)));
  const uint32_t segments = 2 * rings;
  const uint32_t base     = uint32_t(mesh.positions.size());
  for(uint32_t r = 0; r <= rings; ++r)
  {
    const float theta = kPi * float(r) / float(rings);
    for(uint32_t s = 0; s < segments; ++s)
    {
      const float phi = 2.0f * kPi * float(s) / float(segments);
      mesh.positions.push_back({centre[0] + radius * std::sin(theta) * std::cos(phi),
                                centre[1] + radius * std::cos(theta),
                                centre[2] + radius * std::sin(theta) * std::sin(phi)});
    }
  }
  for(uint32_t r = 0; r < rings; ++r)
    for(uint32_t s = 0; s < segments; ++s)
    {
      const uint32_t a = base + r * segments + s, b = base + r * segments + (s + 1) % segments;
      const uint32_t c = a + segments, d = b + segments;
      if(r > 0)
        mesh.triangles.push_back({a, b, c});
      if(r + 1 < rings)
        mesh.triangles.push_back({b, d, c});
    }
}

}  // namespace

TriangleMesh makeTerrain(uint32_t triangles)
{
  const uint32_t side = std::max(1u, uint32_t(std::sqrt(double(triangles) / 2.0)));
  // A few octaves of sines: smooth hills with rougher detail, like real terrain.
  auto height = [](float x, float z) {
    return 6.0f * std::sin(x * 0.021f) * std::cos(z * 0.017f) + 2.0f * std::sin(x * 0.083f + z * 0.061f) +
           0.5f * std::sin(x * 0.37f - z * 0.29f);
  };
  TriangleMesh mesh;
  mesh.positions.reserve(size_t(side + 1) * (side + 1));
  for(uint32_t z = 0; z <= side; ++z)
    for(uint32_t x = 0; x <= side; ++x)
      mesh.positions.push_back({float(x), height(float(x), float(z)), float(z)});
  mesh.triangles.reserve(size_t(side) * side * 2);
  for(uint32_t z = 0; z < side; ++z)
    for(uint32_t x = 0; x < side; ++x)
    {
      const uint32_t v = z * (side + 1) + x;
      mesh.triangles.push_back({v, v + 1, v + side + 2});
      mesh.triangles.push_back({v, v + side + 2, v + side + 1});
    }
  return mesh;
}

TriangleMesh makeCity(uint32_t triangles)
{
  // A ground plane and buildings of mixed footprints and heights on a grid of
  // blocks, each building a box of 12 triangles, some with a tower on top
  // (axis-aligned faces, heavy overlap of neighbouring boxes).
  TriangleMesh                          mesh;
  std::mt19937                          rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const uint32_t                        boxes = std::max(1u, triangles / 12);
  const uint32_t                        side  = std::max(1u, uint32_t(std::sqrt(float(boxes) * 0.8f)));
  const float                           block = 10.0f;
  addQuad(mesh, {0, 0, 0}, {0, 0, block * float(side)}, {block * float(side), 0, block * float(side)},
          {block * float(side), 0, 0});
  for(uint32_t made = 0; mesh.triangles.size() + 12 <= std::max<size_t>(triangles, 14); ++made)
  {
    const uint32_t cell = made % (side * side);
    const float    cx = block * (float(cell % side) + 0.5f), cz = block * (float(cell / side) + 0.5f);
    const float    w = 1.0f + 3.5f * unit(rng), d = 1.0f + 3.5f * unit(rng);
    const float    ox = (unit(rng) - 0.5f) * (block - 2 * w), oz = (unit(rng) - 0.5f) * (block - 2 * d);
    const float    h = 2.0f + 30.0f * unit(rng) * unit(rng);
    addBox(mesh, {cx + ox - w, 0.0f, cz + oz - d}, {cx + ox + w, h, cz + oz + d});
  }
  return mesh;
}

TriangleMesh makeFoliage(uint32_t triangles)
{
  // Trees: a trunk (a thin box) and a crown of long thin leaf triangles in
  // random orientations, the hard case for bounding-box overlap.
  TriangleMesh                          mesh;
  std::mt19937                          rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const uint32_t                        leavesPerTree = 400;
  const uint32_t                        trees         = std::max(1u, triangles / (leavesPerTree + 12));
  const uint32_t                        side          = std::max(1u, uint32_t(std::ceil(std::sqrt(float(trees)))));
  addQuad(mesh, {0, 0, 0}, {0, 0, 8.0f * float(side)}, {8.0f * float(side), 0, 8.0f * float(side)},
          {8.0f * float(side), 0, 0});
  for(uint32_t t = 0; t < trees; ++t)
  {
    const float x      = 8.0f * (float(t % side) + 0.5f + 0.4f * (unit(rng) - 0.5f));
    const float z      = 8.0f * (float(t / side) + 0.5f + 0.4f * (unit(rng) - 0.5f));
    const float height = 4.0f + 4.0f * unit(rng);
    addBox(mesh, {x - 0.15f, 0.0f, z - 0.15f}, {x + 0.15f, height, z + 0.15f});
    const float crown = 1.5f + 1.5f * unit(rng);
    for(uint32_t l = 0; l < leavesPerTree; ++l)
    {
      // A point in the crown, and a leaf: long (0.6), very thin (0.02).
      const float    u = unit(rng) * 2 * kPi, v = std::acos(2 * unit(rng) - 1), r = crown * std::cbrt(unit(rng));
      const Vec3     p{x + r * std::sin(v) * std::cos(u), height + r * std::cos(v), z + r * std::sin(v) * std::sin(u)};
      const float    a = unit(rng) * 2 * kPi, b = unit(rng) * kPi;
      const Vec3     dir{std::sin(b) * std::cos(a), std::cos(b), std::sin(b) * std::sin(a)};
      const Vec3     side2{-dir[2], 0.0f, dir[0]};
      const uint32_t base = uint32_t(mesh.positions.size());
      mesh.positions.push_back(p);
      mesh.positions.push_back(
          {p[0] + 0.6f * dir[0] + 0.02f * side2[0], p[1] + 0.6f * dir[1], p[2] + 0.6f * dir[2] + 0.02f * side2[2]});
      mesh.positions.push_back({p[0] + 0.6f * dir[0] - 0.02f * side2[0], p[1] + 0.6f * dir[1] + 0.03f,
                                p[2] + 0.6f * dir[2] - 0.02f * side2[2]});
      mesh.triangles.push_back({base, base + 1, base + 2});
    }
  }
  return mesh;
}

TriangleMesh makeSpheres(uint32_t triangles)
{
  // Spheres of mixed sizes (radius 0.3 to 3) scattered over a square, the
  // triangle budget shared in proportion to their area.
  TriangleMesh                          mesh;
  std::mt19937                          rng(13);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const uint32_t                        count = std::max(1u, std::min(2000u, triangles / 400 + 1));
  std::vector<std::pair<Vec3, float>>   spheres;
  float                                 totalArea = 0.0f;
  const float                           extent    = 12.0f * std::sqrt(float(count));
  for(uint32_t s = 0; s < count; ++s)
  {
    const float radius = 0.3f + 2.7f * unit(rng) * unit(rng);
    spheres.push_back({{extent * unit(rng), radius + 3.0f * unit(rng), extent * unit(rng)}, radius});
    totalArea += radius * radius;
  }
  for(const auto& [centre, radius] : spheres)
    addSphere(mesh, centre, radius, std::max(24u, uint32_t(float(triangles) * radius * radius / totalArea)));
  return mesh;
}

const std::vector<BuiltinScene>& builtinScenes()
{
  static const std::vector<BuiltinScene> scenes{
      {"terrain", "a fractal height field, two triangles per grid quad", &makeTerrain},
      {"city", "boxes of mixed sizes on a grid of blocks: axis-aligned faces, heavy box overlap", &makeCity},
      {"foliage", "trees with crowns of thin leaf triangles: the hard case for bounding-box overlap", &makeFoliage},
      {"spheres", "scattered tessellated spheres of mixed sizes", &makeSpheres},
  };
  return scenes;
}

}  // namespace clusterlab
