#include "pierce.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab {

bool pierces(const Segment& s, const nvcluster_AABB& box)
{
  float lo = s.tnear, hi = s.tend;
  for(int a = 0; a < 3; ++a)
  {
    const float o = s.origin[a], d = s.direction[a];
    if(d == 0.0f)
    {
      // Parallel to the slab: inside it everywhere or nowhere (no 0 / 0).
      if(o < box.bboxMin[a] || o > box.bboxMax[a])
        return false;
      continue;
    }
    const float t0 = (box.bboxMin[a] - o) / d, t1 = (box.bboxMax[a] - o) / d;
    lo = std::max(lo, std::min(t0, t1));
    hi = std::min(hi, std::max(t0, t1));
  }
  // min and max of t0, t1 do not see an inverted box: it is checked here.
  return lo <= hi && box.bboxMin[0] <= box.bboxMax[0] && box.bboxMin[1] <= box.bboxMax[1] &&
         box.bboxMin[2] <= box.bboxMax[2];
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
