#include "trace/tracing.hpp"

#include "base/timing.hpp"
#include "base/vec3.hpp"
#include "trace/ray_queries.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#if defined(__x86_64__) || defined(_M_X64)
#include <x86intrin.h>
#endif

namespace clusterlab {
namespace {

uint64_t cycleCounter()
{
#if defined(__x86_64__) || defined(_M_X64)
  return __rdtsc();
#else
  return uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

}  // namespace

// The packet width the trace uses: the counting structure traces single
// rays (its callbacks count one ray's visits).
uint32_t packetWidth(const TraceTarget& target, const TraceSettings& s)
{
  return target.kind == Structure::counting ? 1u : s.packets;
}

// Primary rays in packets of N: blocks 4 pixels wide and N / 4 high, which
// tile the 16x16 tiles exactly; lanes outside the image are inactive.
template <int N>
void tracePrimaryPackets(const TraceTarget& target, const CameraRays& rays, const TraceSettings& s, TracedView& out)
{
  constexpr uint32_t kBlockWidth = 4, kBlockHeight = uint32_t(N) / kBlockWidth;
  const bool         timed = s.pixelTimes;
  forEachTile(
      s.width, s.height, s.threads,
      [&](uint32_t x, uint32_t y) {
        if(x % kBlockWidth != 0 || y % kBlockHeight != 0)
          return;
        bool  active[N];
        float origins[N][3], directions[N][3];
        for(uint32_t i = 0; i < uint32_t(N); ++i)
        {
          const uint32_t px = x + i % kBlockWidth, py = y + i / kBlockWidth;
          active[i] = px < s.width && py < s.height;
          for(int a = 0; a < 3; ++a)
            origins[i][a] = rays.origin()[a];
          rays.direction(std::min(px, s.width - 1), std::min(py, s.height - 1), directions[i]);
        }
        const uint64_t c0 = timed ? cycleCounter() : 0;
        Hit            hits[N];
        intersectPacket<N>(target, active, origins, directions, kHuge, hits);
        const float share = timed ? float(cycleCounter() - c0) / float(N) : 0.0f;
        for(uint32_t i = 0; i < uint32_t(N); ++i)
          if(active[i])
          {
            const size_t pixel      = size_t(y + i / kBlockWidth) * s.width + x + i % kBlockWidth;
            out.primary.hits[pixel] = hits[i];
            if(timed)
              out.cycles[pixel] = share;
          }
      },
      timed ? nullptr : &out.times.primaryTiles);
}

// The primary hits of every pixel, and their cycles with pixelTimes.
void tracePrimary(const TraceTarget& target, const CameraRays& rays, const TraceSettings& s, TracedView& out)
{
  switch(packetWidth(target, s))
  {
  case 4:
    return tracePrimaryPackets<4>(target, rays, s, out);
  case 8:
    return tracePrimaryPackets<8>(target, rays, s, out);
  case 16:
    return tracePrimaryPackets<16>(target, rays, s, out);
  default:
    break;
  }
  if(s.pixelTimes || target.kind == Structure::counting)
  {
    // The counting structure's callbacks need a context per ray.
    const bool timed = s.pixelTimes;
    forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
      float          d[3];
      const uint64_t c0 = timed ? cycleCounter() : 0;
      rays.direction(x, y, d);
      intersect(target, rays.origin(), d, kHuge, out.primary.hits[size_t(y) * s.width + x]);
      if(timed)
        out.cycles[size_t(y) * s.width + x] = float(cycleCounter() - c0);
    });
    return;
  }
  // The loop that measures rays per second holds nothing but the ray: one
  // context per tile row, as a renderer would keep it.
  const uint32_t width = s.width;
  Hit* const     hits  = out.primary.hits.data();
  forEachTileRow(
      s.width, s.height, s.threads,
      [&](uint32_t y, uint32_t x0, uint32_t x1) {
        RayContext context;
        for(uint32_t x = x0; x < x1; ++x)
        {
          float d[3];
          rays.direction(x, y, d);
          context.intersect(target, rays.origin(), d, kHuge, hits[size_t(y) * width + x]);
        }
      },
      &out.times.primaryTiles);
}

// The unoccluded AO rays of one hit, `samples` of them from `point` around
// `normal`, in packets of N.
template <int N>
uint32_t openAoRaysPackets(const TraceTarget& target, const float point[3], const float normal[3], uint32_t viewIndex,
                           uint32_t pixel, uint32_t samples, float tnear, float tfar)
{
  uint32_t open = 0;
  for(uint32_t k = 0; k < samples; k += uint32_t(N))
  {
    bool  active[N];
    float a[N][3];
    for(uint32_t i = 0; i < uint32_t(N); ++i)
    {
      active[i] = k + i < samples;
      aoDirection(normal, viewIndex, pixel, std::min(k + i, samples - 1), a[i]);
    }
    const uint32_t blocked = occludedPacket<N>(target, active, point, a, tnear, tfar);
    for(uint32_t i = 0; i < uint32_t(N); ++i)
      open += (active[i] && !(blocked & (1u << i))) ? 1 : 0;
  }
  return open;
}

uint32_t openAoRays(const TraceTarget& target, uint32_t width, const float point[3], const float normal[3],
                    uint32_t viewIndex, uint32_t pixel, uint32_t samples, float tnear, float tfar)
{
  switch(width)
  {
  case 4:
    return openAoRaysPackets<4>(target, point, normal, viewIndex, pixel, samples, tnear, tfar);
  case 8:
    return openAoRaysPackets<8>(target, point, normal, viewIndex, pixel, samples, tnear, tfar);
  case 16:
    return openAoRaysPackets<16>(target, point, normal, viewIndex, pixel, samples, tnear, tfar);
  default:
    break;
  }
  uint32_t open = 0;
  for(uint32_t k = 0; k < samples; ++k)
  {
    float a[3];
    aoDirection(normal, viewIndex, pixel, k, a);
    open += occluded(target, point, a, tnear, tfar) ? 0 : 1;
  }
  return open;
}

// The AO fraction of every hit pixel (cycles added with pixelTimes); returns
// the AO rays traced.
uint64_t traceAo(const TraceTarget& target, const CameraRays& rays, uint32_t viewIndex, const Bounds& bounds,
                 const TraceSettings& s, TracedView& out)
{
  const bool            timed      = s.pixelTimes;
  const uint32_t        width      = packetWidth(target, s);
  const float           aoDistance = s.aoDistance * bounds.diagonal();
  const float           epsilon    = 1e-5f * bounds.diagonal();
  std::atomic<uint64_t> aoRays{0};
  forEachTile(
      s.width, s.height, s.threads,
      [&](uint32_t x, uint32_t y) {
        const uint32_t pixel = y * s.width + x;
        const Hit&     hit   = out.primary.hits[pixel];
        out.ao[pixel]        = 1.0f;
        if(hit.triangle == kNoHit)
          return;
        aoRays.fetch_add(s.aoSamples, std::memory_order_relaxed);
        const uint64_t c0 = timed ? cycleCounter() : 0;
        float          d[3];
        rays.direction(x, y, d);
        const HitFrame frame = exactHitFrame(*target.mesh, hit.triangle, rays.origin(), d);
        const uint32_t open =
            openAoRays(target, width, frame.point, frame.normal, viewIndex, pixel, s.aoSamples, epsilon, aoDistance);
        out.ao[pixel] = float(open) / float(s.aoSamples);
        if(timed)
          out.cycles[pixel] += float(cycleCounter() - c0);
      },
      timed || target.kind == Structure::counting ? nullptr : &out.times.aoTiles);
  return aoRays.load();
}

TracedView traceView(const TraceTarget& target, const Camera& camera, uint32_t viewIndex, const Bounds& bounds,
                     const TraceSettings& s)
{
  TracedView out;
  traceView(target, camera, viewIndex, bounds, s, out);
  return out;
}

void traceView(const TraceTarget& target, const Camera& camera, uint32_t viewIndex, const Bounds& bounds,
               const TraceSettings& s, TracedView& out)
{
  out.primary.width   = s.width;
  out.primary.height  = s.height;
  const size_t pixels = size_t(s.width) * s.height;
  out.primary.hits.resize(pixels);
  out.ao.resize(s.aoSamples > 0 ? pixels : 0);
  out.cycles.resize(s.pixelTimes ? pixels : 0);
  const CameraRays rays(camera, s.width, s.height);
  out.times.primaryTiles.wall.clear(), out.times.primaryTiles.cpu.clear();
  out.times.aoTiles.wall.clear(), out.times.aoTiles.cpu.clear();

  auto start = std::chrono::steady_clock::now();
  tracePrimary(target, rays, s, out);
  out.times.primarySeconds = secondsSince(start);
  out.times.primaryRays    = pixels;

  out.times.aoRays    = 0;
  out.times.aoSeconds = 0.0;
  if(s.aoSamples == 0)
    return;
  start               = std::chrono::steady_clock::now();
  out.times.aoRays    = traceAo(target, rays, viewIndex, bounds, s, out);
  out.times.aoSeconds = secondsSince(start);
}

VisitView countVisits(const ClusteredStructures& clusters, const Camera& camera, uint32_t viewIndex,
                      const Bounds& bounds, const TraceSettings& s, ClusterRayCounts* perCluster)
{
  uint64_t* primaryTally = perCluster ? perCluster->primaryVisits.data() : nullptr;
  uint64_t* aoTally      = perCluster ? perCluster->aoVisits.data() : nullptr;
  VisitView out;
  out.primary.width   = s.width;
  out.primary.height  = s.height;
  const size_t pixels = size_t(s.width) * s.height;
  out.primary.hits.resize(pixels);
  out.primaryVisits.assign(pixels, 0);
  out.aoVisits.assign(pixels, 0);
  const CameraRays  rays(camera, s.width, s.height);
  const TraceTarget counting = clusters.countingTarget();
  forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
    const uint32_t pixel = y * s.width + x;
    float          d[3];
    rays.direction(x, y, d);
    const Hit hit           = intersect(counting, rays.origin(), d, kHuge, &out.primaryVisits[pixel], primaryTally);
    out.primary.hits[pixel] = hit;
    if(hit.triangle == kNoHit)
      return;
    const HitFrame frame = exactHitFrame(*counting.mesh, hit.triangle, rays.origin(), d);
    forEachAoRay(frame.point, frame.normal, viewIndex, pixel, bounds, s,
                 [&](uint32_t, const float o[3], const float a[3], float tnear, float tfar) {
                   uint32_t visits = 0;
                   occluded(counting, o, a, tnear, tfar, &visits, aoTally);
                   out.aoVisits[pixel] += visits;
                 });
  });
  for(const Hit& h : out.primary.hits)
    out.aoRays += h.triangle != kNoHit ? s.aoSamples : 0;
  return out;
}

}  // namespace clusterlab
