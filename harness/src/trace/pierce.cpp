#include "trace/pierce.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab {

bool pierces(const Segment& s, const nvcluster_AABB& box)
{
  // The segment's parameters inside the box: from lo to hi, each end open
  // or closed.
  float lo = s.tnear, hi = s.tend;
  bool  loOpen = false, hiOpen = false;
  for(int a = 0; a < 3; ++a)
  {
    const float bmin = box.bboxMin[a], bmax = box.bboxMax[a], o = s.origin[a], d = s.direction[a];
    if(!(bmin <= bmax))
      return false;                  // empty
    const bool thin = bmin == bmax;  // closed; a proper axis is open
    if(d == 0.0f)
    {
      // Parallel to the slab: inside it everywhere or nowhere (no 0 / 0).
      if(thin ? o != bmin : !(o > bmin && o < bmax))
        return false;
      continue;
    }
    const float t0 = (bmin - o) / d, t1 = (bmax - o) / d;
    const float nearT = std::min(t0, t1), farT = std::max(t0, t1);
    if(nearT > lo)
      lo = nearT, loOpen = !thin;
    else if(nearT == lo)
      loOpen = loOpen || !thin;
    if(farT < hi)
      hi = farT, hiOpen = !thin;
    else if(farT == hi)
      hiOpen = hiOpen || !thin;
  }
  return lo < hi || (lo == hi && !loOpen && !hiOpen);
}

RayCount rayCount(const float origin[3], const float direction[3], float tnear, float end, uint32_t hitBox,
                  float sceneDiagonal)
{
  RayCount ray;
  float    extent = std::fabs(end) + sceneDiagonal;
  for(int a = 0; a < 3; ++a)
  {
    ray.tested.origin[a]    = origin[a];
    ray.tested.direction[a] = direction[a];
    extent                  = std::max(extent, std::fabs(end) + sceneDiagonal + std::fabs(origin[a]));
  }
  ray.tested.tnear = tnear;
  ray.tested.tend  = hitBox == kNoBox ? end : end - 1e-5f * extent;
  ray.hitBox       = hitBox;
  return ray;
}

uint32_t hitBoxShare(const RayCount& ray, std::span<const nvcluster_AABB> boxes)
{
  return ray.hitBox != kNoBox && !pierces(ray.tested, boxes[ray.hitBox]) ? 1 : 0;
}

uint32_t countPiercedBruteForce(const RayCount& ray, std::span<const nvcluster_AABB> boxes)
{
  uint32_t count = 0;
  for(const nvcluster_AABB& b : boxes)
    count += pierces(ray.tested, b) ? 1 : 0;
  return count + hitBoxShare(ray, boxes);
}

}  // namespace clusterlab
