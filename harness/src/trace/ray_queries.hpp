// The ray queries of the trace layer over its structures: single rays
// (closest hit, occlusion), the flat structure's closest hit in a segment,
// and packets of 4, 8 or 16 rays. Inline: they are the inner loops of every
// trace (tracing.cpp) and of the layer's benchmark.
#pragma once

#include "trace/embree_ray.hpp"
#include "trace/structures.hpp"

#include <embree3/rtcore.h>

#include <cstdint>

namespace clusterlab {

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
// cluster boxes entered, and `clusterVisits` (per cluster) has each of them
// added. Inline: it is the inner loop of every trace.
inline void intersect(const TraceTarget& target, const float origin[3], const float direction[3], float tfar, Hit& hit,
                      uint32_t* visits = nullptr, uint64_t* clusterVisits = nullptr)
{
  RTCRayHit       rh = makeRayHit(origin, direction, 0.0f, tfar);
  CountingContext ctx;
  ctx.clusterVisits = clusterVisits;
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
                     uint32_t* visits = nullptr, uint64_t* clusterVisits = nullptr)
{
  Hit hit;
  intersect(target, origin, direction, tfar, hit, visits, clusterVisits);
  return hit;
}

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
// structure `visits` receives the cluster boxes entered (and
// `clusterVisits` each of them, as intersect).
inline bool occluded(const TraceTarget& target, const float origin[3], const float direction[3], float tnear,
                     float tfar, uint32_t* visits = nullptr, uint64_t* clusterVisits = nullptr)
{
  RTCRay ray{};
  ray.org_x = origin[0], ray.org_y = origin[1], ray.org_z = origin[2];
  ray.dir_x = direction[0], ray.dir_y = direction[1], ray.dir_z = direction[2];
  ray.tnear = tnear;
  ray.tfar  = tfar;
  ray.mask  = 0xffffffffu;
  CountingContext ctx;
  ctx.clusterVisits = clusterVisits;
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

}  // namespace clusterlab
