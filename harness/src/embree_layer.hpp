// The Embree layer: RAII handles and the three structures the harness traces.
//
//   flat        one scene holding every triangle;
//   two-level   one bottom-level scene per cluster, each attached to a top-level
//               scene as an instance with the identity transform (the GPU
//               cluster-acceleration-structure layout);
//   counting    the same bottom-level scenes under a top level of user
//               geometries, one per cluster with the cluster's box as bounds:
//               its callbacks count the visit and trace into the cluster's
//               scene, so a ray's visit count is the number of cluster boxes
//               it entered;
//   pierce      user geometries over the cluster boxes (our own float boxes)
//               whose callback only counts the boxes a fixed segment pierces
//               (pierce.hpp) and never shortens the ray, so the count does
//               not depend on Embree's order.
// Embree is called here and in embree_layer.cpp only, with one exception:
// bench/bench_tracing.cpp traces the flat scene straight through
// rtcIntersect1 to measure what this layer costs. Lifetimes follow Embree's
// rules: geometries are committed, attached, then released (the scene keeps
// them); scenes are committed before they are traced.
#pragma once

#include "clustering.hpp"
#include "mesh.hpp"
#include "pierce.hpp"

#include <embree3/rtcore.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace clusterlab {

// `config` is appended to the device configuration after "threads=N" (for
// example "isa=avx2" or "verbose=1"; Embree's syntax, see rtcNewDevice).
class EmbreeDevice
{
public:
  explicit EmbreeDevice(int threads, const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&)            = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice   handle() const { return m_device; }
  int64_t     bytesInUse() const { return m_bytes.load(); }
  std::string takeError();  // the last error Embree reported, or empty

private:
  static void errorCallback(void* user, RTCError code, const char* message);
  static bool memoryCallback(void* user, ssize_t bytes, bool post);

  RTCDevice            m_device = nullptr;
  std::atomic<int64_t> m_bytes{0};
  std::string          m_error;
};

class EmbreeScene
{
public:
  EmbreeScene() = default;
  explicit EmbreeScene(RTCScene scene) : m_scene(scene) {}
  ~EmbreeScene() { reset(); }
  EmbreeScene(EmbreeScene&& o) noexcept : m_scene(o.m_scene) { o.m_scene = nullptr; }
  EmbreeScene& operator=(EmbreeScene&& o) noexcept
  {
    reset();
    m_scene   = o.m_scene;
    o.m_scene = nullptr;
    return *this;
  }
  RTCScene handle() const { return m_scene; }
  void     reset()
  {
    if(m_scene)
      rtcReleaseScene(m_scene);
    m_scene = nullptr;
  }

private:
  RTCScene m_scene = nullptr;
};

struct BuildStats
{
  double  seconds = 0.0;
  int64_t bytes   = 0;  // Embree memory held by the structure, by its monitor
};

// What Embree chooses with a device configuration, found by a probe device of
// that configuration with verbose output (Embree 3 has no property to query):
// `isa` is the best instruction set both the device's enabled targets and
// the library's build support ("sse2", "sse4.2", "avx", "avx2", "avx512"),
// `kernel` the single-ray triangle kernel a committed scene gets (for example
// "avx2::BVH8Triangle4Intersector1Moeller": its prefix is the traversal's
// ISA, BVH4 or BVH8 the tree's width). "unknown" when the output has no such
// line.
struct EmbreeChoice
{
  std::string isa, kernel;
};
EmbreeChoice probeEmbree(const std::string& config);

// A triangle hit: the triangle's index in the mesh, or kNoHit.
inline constexpr uint32_t kNoHit = 0xffffffffu;

enum class Structure
{
  flat,
  twoLevel,
  counting,
};

class ClusteredStructures;

// What a ray is traced against: a scene, which of the three structures it is,
// the mesh it was built from (hits name its triangles; AO rays start from
// them), and for the clustered ones the structures that map a hit back to its
// mesh triangle (null for flat).
struct TraceTarget
{
  RTCScene                   scene    = nullptr;
  Structure                  kind     = Structure::flat;
  const TriangleMesh*        mesh     = nullptr;
  const ClusteredStructures* clusters = nullptr;
};

class FlatStructure
{
public:
  FlatStructure(EmbreeDevice& device, const TriangleMesh& mesh);
  RTCScene          scene() const { return m_scene.handle(); }
  TraceTarget       target() const { return {scene(), Structure::flat, m_mesh, nullptr}; }
  const BuildStats& stats() const { return m_stats; }

private:
  const TriangleMesh* m_mesh;  // the caller's; it outlives the structure
  EmbreeScene         m_scene;
  BuildStats          m_stats;
};

// Per-ray data of the counting structure, carried in the intersect context.
struct CountingContext
{
  RTCIntersectContext context;  // first: Embree passes this pointer back
  uint32_t            visits = 0;
};

// The two-level and counting structures of one clustering. They share
// ownership of the clustering (hits map back to mesh triangles through it),
// so it lives as long as they do whatever the caller keeps; a caller that
// builds many structures of one clustering shares one copy, not many.
class ClusteredStructures
{
public:
  ClusteredStructures(EmbreeDevice& device, const TriangleMesh& mesh, std::shared_ptr<const Clustering> clustering,
                      bool parallel);

  RTCScene          twoLevel() const { return m_twoLevel.handle(); }
  RTCScene          counting() const { return m_counting.handle(); }
  TraceTarget       twoLevelTarget() const { return {twoLevel(), Structure::twoLevel, m_mesh, this}; }
  TraceTarget       countingTarget() const { return {counting(), Structure::counting, m_mesh, this}; }
  const Clustering& clustering() const { return *m_clustering; }
  const BuildStats& bottomStats() const { return m_bottom; }
  const BuildStats& topStats() const { return m_top; }
  const BuildStats& countingStats() const { return m_countingTop; }
  // The mesh triangle of a hit in cluster `cluster` at local triangle `local`.
  uint32_t triangle(uint32_t cluster, uint32_t local) const
  {
    return m_clustering->items[m_clustering->ranges[cluster].offset + local];
  }

  // What the counting structure's callbacks need of cluster c.
  struct ClusterUserData
  {
    RTCScene  bottom;
    RTCBounds bounds;
  };

private:
  const TriangleMesh*               m_mesh;  // the caller's; it outlives the structures
  std::shared_ptr<const Clustering> m_clustering;
  std::vector<EmbreeScene>          m_bottomScenes;
  std::vector<ClusterUserData>      m_userData;
  EmbreeScene                       m_twoLevel;
  EmbreeScene                       m_counting;
  BuildStats                        m_bottom, m_top, m_countingTop;
};

// A primary-ray result: distance and mesh triangle (kNoHit for a miss); two
// structures agree on a pixel when their distances do. No normal: the AO
// rays start from the exact hit frame of the triangle (tracing.cpp), so the
// loop that times primary rays stores 8 bytes a ray, not 20.
struct Hit
{
  float    t        = 0.0f;
  uint32_t triangle = kNoHit;
};

// The ray setup every single-ray query shares.
inline RTCRayHit makeRayHit(const float origin[3], const float direction[3], float tnear, float tfar)
{
  RTCRayHit rh;
  rh.ray.org_x = origin[0], rh.ray.org_y = origin[1], rh.ray.org_z = origin[2];
  rh.ray.dir_x = direction[0], rh.ray.dir_y = direction[1], rh.ray.dir_z = direction[2];
  rh.ray.tnear     = tnear;
  rh.ray.tfar      = tfar;
  rh.ray.time      = 0.0f;
  rh.ray.mask      = 0xffffffffu;
  rh.ray.id        = 0;
  rh.ray.flags     = 0;
  rh.hit.geomID    = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// A closest-hit query's answer as a Hit: the mesh triangle through the
// structure's mapping.
inline void toHit(const TraceTarget& target, const RTCRayHit& rh, Hit& hit)
{
  if(rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
  {
    hit.triangle = kNoHit;
    return;
  }
  hit.t = rh.ray.tfar;
  switch(target.kind)
  {
  case Structure::flat:
    hit.triangle = rh.hit.primID;  // one geometry, triangles in mesh order
    break;
  case Structure::twoLevel:
    hit.triangle = target.clusters->triangle(rh.hit.instID[0], rh.hit.primID);
    break;
  case Structure::counting:
    hit.triangle = target.clusters->triangle(rh.hit.geomID, rh.hit.primID);
    break;
  }
}

// Closest hit of one ray; for the counting structure `visits` receives the
// cluster boxes entered. Inline: it is the inner loop of every trace.
inline void intersect(const TraceTarget& target, const float origin[3], const float direction[3], float tfar, Hit& hit,
                      uint32_t* visits = nullptr)
{
  RTCRayHit       rh = makeRayHit(origin, direction, 0.0f, tfar);
  CountingContext ctx;
  rtcInitIntersectContext(&ctx.context);
  rtcIntersect1(target.scene, &ctx.context, &rh);
  if(visits)
    *visits = ctx.visits;
  toHit(target, rh, hit);
}

// One intersect context for many single rays of one thread, as a renderer
// keeps it: for flat and two-level, whose rays carry nothing of their own
// (the counting structure's context carries each ray's visits).
class RayContext
{
public:
  RayContext() { rtcInitIntersectContext(&m_context); }
  void intersect(const TraceTarget& target, const float origin[3], const float direction[3], float tfar, Hit& hit)
  {
    RTCRayHit rh = makeRayHit(origin, direction, 0.0f, tfar);
    rtcIntersect1(target.scene, &m_context, &rh);
    toHit(target, rh, hit);
  }

private:
  RTCIntersectContext m_context;
};

inline Hit intersect(const TraceTarget& target, const float origin[3], const float direction[3], float tfar,
                     uint32_t* visits = nullptr)
{
  Hit hit;
  intersect(target, origin, direction, tfar, hit, visits);
  return hit;
}

// The closest hit of a flat structure between tnear and tfar: its distance
// and triangle, or tfar and kNoHit (the end of an AO ray's segment).
struct RayEnd
{
  float    t        = 0.0f;
  uint32_t triangle = kNoHit;
};
inline RayEnd closestFlatHit(const FlatStructure& flat, const float origin[3], const float direction[3], float tnear,
                             float tfar)
{
  RTCRayHit           rh = makeRayHit(origin, direction, tnear, tfar);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(flat.scene(), &context, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? RayEnd{tfar, kNoHit} : RayEnd{rh.ray.tfar, rh.hit.primID};
}

// Whether anything blocks the ray between tnear and tfar; for the counting
// structure `visits` receives the cluster boxes entered.
inline bool occluded(const TraceTarget& target, const float origin[3], const float direction[3], float tnear,
                     float tfar, uint32_t* visits = nullptr)
{
  RTCRay ray{};
  ray.org_x = origin[0], ray.org_y = origin[1], ray.org_z = origin[2];
  ray.dir_x = direction[0], ray.dir_y = direction[1], ray.dir_z = direction[2];
  ray.tnear = tnear;
  ray.tfar  = tfar;
  ray.mask  = 0xffffffffu;
  CountingContext ctx;
  rtcInitIntersectContext(&ctx.context);
  rtcOccluded1(target.scene, &ctx.context, &ray);
  if(visits)
    *visits = ctx.visits;
  return ray.tfar < 0.0f;  // set to -inf when blocked
}

// Embree's packet types and calls of width N (4, 8 or 16).
template <int N> struct RayPacket;
template <> struct RayPacket<4>
{
  using RayHit = RTCRayHit4;
  using Ray    = RTCRay4;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r)
  {
    rtcIntersect4(valid, s, c, r);
  }
  static void occluded(const int* valid, RTCScene s, RTCIntersectContext* c, Ray* r) { rtcOccluded4(valid, s, c, r); }
};
template <> struct RayPacket<8>
{
  using RayHit = RTCRayHit8;
  using Ray    = RTCRay8;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r)
  {
    rtcIntersect8(valid, s, c, r);
  }
  static void occluded(const int* valid, RTCScene s, RTCIntersectContext* c, Ray* r) { rtcOccluded8(valid, s, c, r); }
};
template <> struct RayPacket<16>
{
  using RayHit = RTCRayHit16;
  using Ray    = RTCRay16;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r)
  {
    rtcIntersect16(valid, s, c, r);
  }
  static void occluded(const int* valid, RTCScene s, RTCIntersectContext* c, Ray* r) { rtcOccluded16(valid, s, c, r); }
};

// Packets of N rays (active[i] false for unused lanes), for flat and
// two-level structures: closest hits into hits[i].
template <int N>
void intersectPacket(const TraceTarget& target, const bool active[N], const float origin[N][3],
                     const float direction[N][3], float tfar, Hit hits[N])
{
  alignas(64) int                           valid[N];
  alignas(64) typename RayPacket<N>::RayHit rh{};
  for(int i = 0; i < N; ++i)
  {
    valid[i]        = active[i] ? -1 : 0;
    rh.ray.org_x[i] = origin[i][0], rh.ray.org_y[i] = origin[i][1], rh.ray.org_z[i] = origin[i][2];
    rh.ray.dir_x[i] = direction[i][0], rh.ray.dir_y[i] = direction[i][1], rh.ray.dir_z[i] = direction[i][2];
    rh.ray.tnear[i]     = 0.0f;
    rh.ray.tfar[i]      = tfar;
    rh.ray.mask[i]      = 0xffffffffu;
    rh.hit.geomID[i]    = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RayPacket<N>::intersect(valid, target.scene, &context, &rh);
  for(int i = 0; i < N; ++i)
  {
    hits[i] = Hit{};
    if(!active[i] || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID)
      continue;
    hits[i].t        = rh.ray.tfar[i];
    hits[i].triangle = target.kind == Structure::twoLevel
                           ? target.clusters->triangle(rh.hit.instID[0][i], rh.hit.primID[i])
                           : rh.hit.primID[i];
  }
}

// Occlusion of N rays from one origin; returns a mask of the blocked lanes.
template <int N>
uint32_t occludedPacket(const TraceTarget& target, const bool active[N], const float origin[3],
                        const float direction[N][3], float tnear, float tfar)
{
  alignas(64) int                        valid[N];
  alignas(64) typename RayPacket<N>::Ray ray{};
  for(int i = 0; i < N; ++i)
  {
    valid[i]     = active[i] ? -1 : 0;
    ray.org_x[i] = origin[0], ray.org_y[i] = origin[1], ray.org_z[i] = origin[2];
    ray.dir_x[i] = direction[i][0], ray.dir_y[i] = direction[i][1], ray.dir_z[i] = direction[i][2];
    ray.tnear[i] = tnear;
    ray.tfar[i]  = tfar;
    ray.mask[i]  = 0xffffffffu;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RayPacket<N>::occluded(valid, target.scene, &context, &ray);
  uint32_t blocked = 0;
  for(int i = 0; i < N; ++i)
    blocked |= (active[i] && ray.tfar[i] < 0.0f) ? (1u << i) : 0u;
  return blocked;
}

// The pierce structure over a clustering's boxes: count(ray) is the ray's
// count (pierce.hpp), as countPiercedBruteForce gives it.
// Embree only proposes candidates: each box is given to it padded and the
// ray a little longer than the segment, and the callback decides with
// pierces() on the box itself, counts, and never reports a hit, so every
// candidate is tested once whatever the order.
class PierceStructure
{
public:
  PierceStructure(EmbreeDevice& device, std::vector<nvcluster_AABB> boxes);
  uint32_t          count(const RayCount& ray) const;
  const BuildStats& stats() const { return m_stats; }

private:
  std::vector<nvcluster_AABB> m_boxes;
  EmbreeScene                 m_scene;
  BuildStats                  m_stats;
};

std::string embreeVersion();

}  // namespace clusterlab
