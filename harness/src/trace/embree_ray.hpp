// The ray setup every single-ray query of the trace layer shares: the
// structures' own queries (the pierce count) and ray_queries.hpp.
#pragma once

#include <embree3/rtcore.h>

namespace clusterlab {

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

}  // namespace clusterlab
