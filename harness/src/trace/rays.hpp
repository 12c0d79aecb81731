// The rays every measurement shares: the scene's bounds, the image's tiles,
// each pixel's primary ray, and the AO rays from the exact frame of its hit.
// Timed tracing (tracing.hpp), the exact counts (exact_counts.hpp) and the
// hit agreement (hit_agreement.hpp) all make their rays here, so each of them
// traces the same rays, bit for bit.
#pragma once

#include "base/parallel_for.hpp"
#include "scene/mesh.hpp"
#include "trace/trace_results.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace clusterlab {

struct Bounds
{
  Vec3  lo{kHuge, kHuge, kHuge};
  Vec3  hi{-kHuge, -kHuge, -kHuge};
  float diagonal() const;
};
Bounds meshBounds(const TriangleMesh& mesh);

struct TraceSettings
{
  uint32_t width      = 1024;
  uint32_t height     = 768;
  uint32_t aoSamples  = 8;
  float    aoDistance = 0.1f;  // fraction of the scene's diagonal
  int      threads    = 0;     // 0: all
  // Rays per Embree call for flat and two-level: 1 (rtcIntersect1 /
  // rtcOccluded1), 4, 8 or 16 (rtcIntersect4/8/16, rtcOccluded4/8/16).
  // Visit counts always use single rays.
  uint32_t packets = 1;
  // Read the cycle counter around every pixel (for the trace-time heatmap).
  // Off for the passes that measure rays per second: in a virtual machine the
  // counter can cost as much as a ray.
  bool pixelTimes = false;
};

// One view's primary hits (reference: the flat structure).
struct PrimaryFrame
{
  uint32_t         width = 0, height = 0;
  std::vector<Hit> hits;
};

// A camera's primary rays at one image size: the basis, the field of view's
// scale and the aspect ratio are worked out once per view, so a ray costs
// only its pixel's offset and one normalisation.
class CameraRays
{
public:
  CameraRays(const Camera& camera, uint32_t width, uint32_t height);
  const float* origin() const { return m_origin; }
  // Ray direction of pixel (x, y) through its centre, of unit length.
  void direction(uint32_t x, uint32_t y, float direction[3]) const;

private:
  float    m_origin[3];
  Vec3     m_forward, m_right, m_up;
  float    m_scale, m_aspect;
  uint32_t m_width, m_height;
};

// The AO sample directions are cosine-weighted around the normal facing the
// viewer; their random numbers hash (view, pixel, sample), so every run and
// every structure traces the same rays.
void aoDirection(const float normal[3], uint32_t view, uint32_t pixel, uint32_t sample, float direction[3]);

// Where a flat hit's AO rays start: the primary ray's distance to the hit
// triangle's plane, the point there and the plane's normal facing the
// viewer, worked out in double from the triangle's vertices (not Embree's
// distance and normal, whose last bits depend on the ISA).
struct HitFrame
{
  float t = 0.0f;
  float point[3]{}, normal[3]{};
};

// The hit frame every AO ray starts from, timed, counted by Embree or
// counted exactly alike, on mesh triangle `triangle`: the ray's distance to
// the triangle's plane, the point there and the plane's normal facing the
// viewer, in double from the vertices. Unlike Embree's distance and normal,
// whose last bits change with the ISA's kernels, these are the same on every
// machine, and with them the AO rays.
HitFrame exactHitFrame(const TriangleMesh& mesh, uint32_t triangle, const float origin[3], const float direction[3]);

inline constexpr uint32_t kTile = 16;  // the image is traced in tiles of kTile x kTile pixels

// The clocks of a timed pass, per tile: the wall seconds it took (steady
// clock) and the CPU seconds of the thread that ran it
// (CLOCK_THREAD_CPUTIME_ID, which leaves out the time the thread waited or
// was preempted). A tile runs start to end on one thread, so a preemption
// lands in one tile's wall time, and per-tile estimators can set it aside
// (base/timing_estimators.hpp).
struct TileTimes
{
  std::vector<double> wall, cpu;  // per tile, in tile order
};
double threadCpuSeconds();
double steadySeconds();

// Runs body(y, x0, x1) over the rows of the image's tiles (pixels x0 to
// x1 - 1 of row y), the tiles in parallel, in an arena of the requested
// thread count; with `clock`, each tile's times are recorded in it.
template <class Body>
void forEachTileRow(uint32_t width, uint32_t height, int threads, const Body& body, TileTimes* clock = nullptr)
{
  const uint32_t tilesX = (width + kTile - 1) / kTile, tilesY = (height + kTile - 1) / kTile;
  if(clock)
  {
    clock->wall.assign(size_t(tilesX) * tilesY, 0.0);
    clock->cpu.assign(size_t(tilesX) * tilesY, 0.0);
  }
  auto tiles = [&] {
    parallelFor(tilesX * tilesY, [&](uint32_t tile) {
      const double   wall0 = clock ? steadySeconds() : 0.0, cpu0 = clock ? threadCpuSeconds() : 0.0;
      const uint32_t x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
      const uint32_t x1 = std::min(width, x0 + kTile), y1 = std::min(height, y0 + kTile);
      for(uint32_t y = y0; y < y1; ++y)
        body(y, x0, x1);
      if(clock)
      {
        clock->cpu[tile]  = threadCpuSeconds() - cpu0;
        clock->wall[tile] = steadySeconds() - wall0;
      }
    });
  };
  if(threads > 0)
    runInArena(threads, tiles);
  else
    tiles();
}

// Runs body(x, y) for every pixel, tile by tile.
template <class Body>
void forEachTile(uint32_t width, uint32_t height, int threads, const Body& body, TileTimes* clock = nullptr)
{
  forEachTileRow(
      width, height, threads,
      [&](uint32_t y, uint32_t x0, uint32_t x1) {
        for(uint32_t x = x0; x < x1; ++x)
          body(x, y);
      },
      clock);
}

// The AO rays of one hit pixel from its hit point and its normal facing the
// viewer: body(sample, origin, direction, tnear, tfar) for each sample.
template <class Body>
void forEachAoRay(const float point[3], const float normal[3], uint32_t viewIndex, uint32_t pixel, const Bounds& bounds,
                  const TraceSettings& s, const Body& body)
{
  const float aoDistance = s.aoDistance * bounds.diagonal(), epsilon = 1e-5f * bounds.diagonal();
  for(uint32_t k = 0; k < s.aoSamples; ++k)
  {
    float a[3];
    aoDirection(normal, viewIndex, pixel, k, a);
    body(k, point, a, epsilon, aoDistance);
  }
}

}  // namespace clusterlab
