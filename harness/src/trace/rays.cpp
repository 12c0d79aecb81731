#include "trace/rays.hpp"

#include "base/vec3.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

namespace clusterlab {
namespace {

uint32_t hash(uint32_t x)
{
  // lowbias32 (Chris Wellons): a well-mixed 32-bit integer hash.
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

}  // namespace

double threadCpuSeconds()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double steadySeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

HitFrame exactHitFrame(const TriangleMesh& mesh, uint32_t triangle, const float origin[3], const float direction[3])
{
  HitFrame   frame;
  const Tri& tri = mesh.triangles[triangle];
  double     v[3][3], o[3], d[3];
  for(size_t a = 0; a < 3; ++a)
  {
    for(size_t j = 0; j < 3; ++j)
      v[j][a] = mesh.positions[tri[j]][a];
    o[a] = origin[a], d[a] = direction[a];
  }
  const double e1[3]{v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
  const double e2[3]{v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
  const double n[3]{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double nd = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
  const double t  = nd != 0 ? (n[0] * (v[0][0] - o[0]) + n[1] * (v[0][1] - o[1]) + n[2] * (v[0][2] - o[2])) / nd : 0.0;
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double facing = (nd > 0 ? -1.0 : 1.0) / (length > 0 ? length : 1.0);
  for(size_t a = 0; a < 3; ++a)
  {
    frame.point[a]  = float(o[a] + t * d[a]);
    frame.normal[a] = length > 0 ? float(n[a] * facing) : (a == 2 ? 1.0f : 0.0f);
  }
  frame.t = float(t);
  return frame;
}

float Bounds::diagonal() const
{
  const float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

Bounds meshBounds(const TriangleMesh& mesh)
{
  Bounds b;
  for(const Vec3& p : mesh.positions)
    for(size_t a = 0; a < 3; ++a)
      b.lo[a] = std::min(b.lo[a], p[a]), b.hi[a] = std::max(b.hi[a], p[a]);
  return b;
}

CameraRays::CameraRays(const Camera& camera, uint32_t width, uint32_t height)
    : m_origin{camera.position[0], camera.position[1], camera.position[2]}, m_forward(normalize(camera.forward())),
      m_right(normalize(cross(m_forward, camera.up))), m_up(cross(m_right, m_forward)),
      m_scale(std::tan(camera.yfov / 2)), m_aspect(float(width) / float(height)), m_width(width), m_height(height)
{
}

void CameraRays::direction(uint32_t x, uint32_t y, float direction[3]) const
{
  // The same expressions, in the same order, as when they were worked out per
  // ray: the directions (and so every hit) are bit for bit what they were.
  const float u = (2.0f * (float(x) + 0.5f) / float(m_width) - 1.0f) * m_scale * m_aspect;
  const float v = (1.0f - 2.0f * (float(y) + 0.5f) / float(m_height)) * m_scale;
  const Vec3  d = normalize({m_forward[0] + u * m_right[0] + v * m_up[0], m_forward[1] + u * m_right[1] + v * m_up[1],
                             m_forward[2] + u * m_right[2] + v * m_up[2]});
  direction[0] = d[0], direction[1] = d[1], direction[2] = d[2];
}

void aoDirection(const float normal[3], uint32_t view, uint32_t pixel, uint32_t sample, float direction[3])
{
  const uint32_t h1 = hash(pixel * 0x9e3779b9u ^ hash(view * 977u + sample));
  const uint32_t h2 = hash(h1 ^ 0x68e31da4u);
  const float    u1 = float(h1 >> 8) * (1.0f / 16777216.0f), u2 = float(h2 >> 8) * (1.0f / 16777216.0f);
  // Cosine-weighted: a uniform point on the unit disc, lifted to the hemisphere.
  const float r = std::sqrt(u1), phi = 2.0f * 3.14159265f * u2;
  const float lx = r * std::cos(phi), ly = r * std::sin(phi), lz = std::sqrt(std::max(0.0f, 1.0f - u1));
  const Vec3  n{normal[0], normal[1], normal[2]};
  const Vec3  t = normalize(std::fabs(n[0]) > 0.5f ? cross(n, {0, 1, 0}) : cross(n, {1, 0, 0}));
  const Vec3  b = cross(n, t);
  for(size_t a = 0; a < 3; ++a)
    direction[a] = lx * t[a] + ly * b[a] + lz * n[a];
}

}  // namespace clusterlab
