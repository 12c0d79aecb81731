#include "trace/tracing.hpp"

#include "base/parallel_for.hpp"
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

constexpr uint32_t kTile = 16;

uint64_t cycleCounter()
{
#if defined(__x86_64__) || defined(_M_X64)
  return __rdtsc();
#else
  return uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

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

// Runs body(y, x0, x1) over the rows of the image's tiles (pixels x0 to
// x1 - 1 of row y), the tiles in parallel, in an arena of the requested
// thread count.
template <class Body> void forEachTileRow(uint32_t width, uint32_t height, int threads, const Body& body)
{
  const uint32_t tilesX = (width + kTile - 1) / kTile, tilesY = (height + kTile - 1) / kTile;
  auto           tiles = [&] {
    parallelFor(tilesX * tilesY, [&](uint32_t tile) {
      const uint32_t x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
      const uint32_t x1 = std::min(width, x0 + kTile), y1 = std::min(height, y0 + kTile);
      for(uint32_t y = y0; y < y1; ++y)
        body(y, x0, x1);
    });
  };
  if(threads > 0)
    runInArena(threads, tiles);
  else
    tiles();
}

// Runs body(x, y) for every pixel, tile by tile.
template <class Body> void forEachTile(uint32_t width, uint32_t height, int threads, const Body& body)
{
  forEachTileRow(width, height, threads, [&](uint32_t y, uint32_t x0, uint32_t x1) {
    for(uint32_t x = x0; x < x1; ++x)
      body(x, y);
  });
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

// The hit frame every AO ray starts from, timed, counted by Embree or
// counted exactly alike, on mesh triangle `triangle`: the ray's distance to
// the triangle's plane, the point there and the plane's normal facing the
// viewer, in double from the vertices. Unlike Embree's distance and normal,
// whose last bits change with the ISA's kernels, these are the same on every
// machine, and with them the AO rays.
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

}  // namespace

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
  forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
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
  });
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
  forEachTileRow(s.width, s.height, s.threads, [&](uint32_t y, uint32_t x0, uint32_t x1) {
    RayContext context;
    for(uint32_t x = x0; x < x1; ++x)
    {
      float d[3];
      rays.direction(x, y, d);
      context.intersect(target, rays.origin(), d, kHuge, hits[size_t(y) * width + x]);
    }
  });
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
  forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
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
  });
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

static_assert(sizeof(HitFrame) == 28, "the memory estimate counts 28 bytes a pixel and view (run_options.hpp)");

FlatView flatView(const FlatStructure& flat, const TriangleMesh& mesh, const Camera& camera, uint32_t viewIndex,
                  const Bounds& bounds, const TraceSettings& s, const PrimaryFrame& flatHits)
{
  FlatView view;
  view.camera = camera;
  view.index  = viewIndex;
  view.frames.resize(size_t(s.width) * s.height);
  view.aoEnds.resize(size_t(s.width) * s.height * s.aoSamples);
  const CameraRays rays(camera, s.width, s.height);
  forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
    const uint32_t pixel = y * s.width + x;
    if(flatHits.hits[pixel].triangle == kNoHit)
      return;
    float d[3];
    rays.direction(x, y, d);
    const HitFrame& frame = view.frames[pixel] = exactHitFrame(mesh, flatHits.hits[pixel].triangle, rays.origin(), d);
    forEachAoRay(frame.point, frame.normal, viewIndex, pixel, bounds, s,
                 [&](uint32_t k, const float o[3], const float a[3], float tnear, float tfar) {
                   view.aoEnds[size_t(pixel) * s.aoSamples + k] = closestFlatHit(flat, o, a, tnear, tfar);
                 });
  });
  return view;
}

namespace {

// Every exactly counted ray of a view, from the flat hits, in parallel over
// tiles: count(pixel, isAo, ray) with ray.hitBox the mesh triangle the ray
// ends on (kNoBox for a miss). The one place that decides each ray's
// segment for the pierced and the traversal counts.
template <class Count>
void forEachExactRay(const PrimaryFrame& flatHits, const FlatView& view, const Bounds& bounds, const TraceSettings& s,
                     Count&& count)
{
  const float      diagonal = bounds.diagonal();
  const CameraRays rays(view.camera, s.width, s.height);
  forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
    const uint32_t pixel = y * s.width + x;
    const Hit&     hit   = flatHits.hits[pixel];
    float          d[3];
    rays.direction(x, y, d);
    if(hit.triangle == kNoHit)
    {
      count(pixel, false, rayCount(rays.origin(), d, 0.0f, kHuge, kNoBox, diagonal));
      return;
    }
    const HitFrame& frame = view.frames[pixel];
    count(pixel, false, rayCount(rays.origin(), d, 0.0f, frame.t, hit.triangle, diagonal));
    forEachAoRay(frame.point, frame.normal, view.index, pixel, bounds, s,
                 [&](uint32_t k, const float o[3], const float a[3], float tnear, float) {
                   const RayEnd& e = view.aoEnds[size_t(pixel) * s.aoSamples + k];
                   count(pixel, true, rayCount(o, a, tnear, e.t, e.triangle, diagonal));
                 });
  });
}

uint64_t aoRaysOf(const PrimaryFrame& flatHits, const TraceSettings& s)
{
  uint64_t rays = 0;
  for(const Hit& h : flatHits.hits)
    rays += h.triangle != kNoHit ? s.aoSamples : 0;
  return rays;
}

// Per-pixel counts summed in pixel order: the same total whatever the tiles.
ViewCost summed(const std::vector<TraversalCounts>& primary, const std::vector<TraversalCounts>& ao)
{
  ViewCost cost;
  for(size_t p = 0; p < primary.size(); ++p)
    cost.primary.add(primary[p]), cost.ao.add(ao[p]);
  return cost;
}

}  // namespace

ClusteredView countClusteredView(const PierceStructure& boxes, const TwoLevelReference& reference,
                                 const PrimaryFrame& flatHits, const FlatView& view, const Bounds& bounds,
                                 const TraceSettings& s, ClusterRayCounts* perCluster)
{
  uint64_t*                    primaryTally = perCluster ? perCluster->primaryPierced.data() : nullptr;
  uint64_t*                    aoTally      = perCluster ? perCluster->aoPierced.data() : nullptr;
  ClusteredView                out;
  const size_t                 pixels = size_t(s.width) * s.height;
  std::vector<TraversalCounts> primaryCost(pixels), aoCost(pixels);
  out.pierced.primary.assign(pixels, 0);
  out.pierced.ao.assign(pixels, 0);
  forEachExactRay(flatHits, view, bounds, s, [&](uint32_t pixel, bool isAo, const RayCount& ray) {
    (isAo ? aoCost : primaryCost)[pixel].add(twoLevelRayCost(reference, ray));
    RayCount toCluster = ray;  // the pierced count ends on the hit's cluster box
    toCluster.hitBox   = ray.hitBox == kNoBox ? kNoBox : reference.clusterOfTriangle[ray.hitBox];
    (isAo ? out.pierced.ao : out.pierced.primary)[pixel] += boxes.count(toCluster, isAo ? aoTally : primaryTally);
  });
  out.pierced.aoRays = aoRaysOf(flatHits, s);
  out.cost           = summed(primaryCost, aoCost);
  return out;
}

ViewCost countFlatCost(const ReferenceBvh& flat, const PrimaryFrame& flatHits, const FlatView& view,
                       const Bounds& bounds, const TraceSettings& s)
{
  const size_t                 pixels = size_t(s.width) * s.height;
  std::vector<TraversalCounts> primary(pixels), ao(pixels);
  forEachExactRay(flatHits, view, bounds, s, [&](uint32_t pixel, bool isAo, const RayCount& ray) {
    (isAo ? ao : primary)[pixel].add(flatRayCost(flat, ray));
  });
  return summed(primary, ao);
}

Agreement compareHits(const PrimaryFrame& reference, const PrimaryFrame& other, const EdgeTest& onEdge)
{
  Agreement a;
  for(size_t k = 0; k < reference.hits.size() && k < other.hits.size(); ++k)
  {
    const Hit& r = reference.hits[k];
    const Hit& o = other.hits[k];
    ++a.rays;
    const bool rMiss = r.triangle == kNoHit, oMiss = o.triangle == kNoHit;
    if(rMiss && oMiss)
      ++a.agreeing;
    else if(!rMiss && !oMiss && std::fabs(r.t - o.t) <= 1e-4f * std::max(r.t, o.t))
    {
      ++a.agreeing;
      a.ties += r.triangle != o.triangle ? 1 : 0;
    }
    // The structure that went further passed the nearer hit's triangle.
    else if(onEdge && onEdge(uint32_t(k), oMiss || (!rMiss && r.t < o.t) ? r.triangle : o.triangle))
      ++a.edgeCracks;
  }
  return a;
}

double distanceFromBoundary(const TriangleMesh& mesh, uint32_t triangle, const double point[3])
{
  const Tri& tri     = mesh.triangles[triangle];
  double     nearest = std::numeric_limits<double>::infinity();
  for(size_t e = 0; e < 3; ++e)
  {
    const Vec3& a = mesh.positions[tri[e]];
    const Vec3& b = mesh.positions[tri[(e + 1) % 3]];
    double      ab[3], ap[3], abab = 0, apab = 0;
    for(size_t j = 0; j < 3; ++j)
    {
      ab[j] = double(b[j]) - a[j], ap[j] = point[j] - a[j];
      abab += ab[j] * ab[j], apab += ap[j] * ab[j];
    }
    // The nearest point of the edge segment is a + s (b - a), s in [0, 1].
    const double along   = abab > 0 ? std::clamp(apab / abab, 0.0, 1.0) : 0.0;
    double       squared = 0;
    for(size_t j = 0; j < 3; ++j)
      squared += (ap[j] - along * ab[j]) * (ap[j] - along * ab[j]);
    nearest = std::min(nearest, std::sqrt(squared));
  }
  return nearest;
}

EdgeTest primaryEdgeTest(const TriangleMesh& mesh, const Camera& camera, uint32_t width, uint32_t height,
                         double tolerance)
{
  return [&mesh, rays = CameraRays(camera, width, height), width, tolerance](uint32_t pixel, uint32_t triangle) {
    float d[3];
    rays.direction(pixel % width, pixel / width, d);
    const HitFrame frame = exactHitFrame(mesh, triangle, rays.origin(), d);
    double         point[3];
    for(size_t j = 0; j < 3; ++j)
      point[j] = double(rays.origin()[j]) + double(frame.t) * d[j];
    return distanceFromBoundary(mesh, triangle, point) <= tolerance;
  };
}

}  // namespace clusterlab
