// The plain results of the trace layer, free of Embree: hits, ray ends,
// build figures. The structures that make them are in structures.hpp.
#pragma once

#include <cstdint>

namespace clusterlab {

// A triangle hit: the triangle's index in the mesh, or kNoHit.
inline constexpr uint32_t kNoHit = 0xffffffffu;

// A primary-ray result: distance and mesh triangle (kNoHit for a miss); two
// structures agree on a pixel when their distances do. No normal: the AO
// rays start from the exact hit frame of the triangle (tracing.cpp), so the
// loop that times primary rays stores 8 bytes a ray, not 20.
struct Hit
{
  float    t        = 0.0f;
  uint32_t triangle = kNoHit;
};

// The closest hit of a flat structure between tnear and tfar: its distance
// and triangle, or tfar and kNoHit (the end of an AO ray's segment).
struct RayEnd
{
  float    t        = 0.0f;
  uint32_t triangle = kNoHit;
};
struct BuildStats
{
  double  seconds = 0.0;
  int64_t bytes   = 0;  // Embree memory held by the structure, by its monitor
};

}  // namespace clusterlab
