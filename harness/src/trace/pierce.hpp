// The exact traversal metric: how many cluster boxes the segment of a ray
// pierces, from the ray's start to where it ends (its closest hit, or its
// maximum distance). Unlike the counting structure's visits, which are the
// boxes Embree's traversal happens to enter on this CPU (its BVH and its
// order depend on the instruction set), the count depends only on the boxes
// and the segment, so it is the same on every machine. It is what an ideal
// front-to-back traversal of a perfect top level must enter.
#pragma once

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>

namespace clusterlab {

// The points origin + t * direction with tnear <= t <= tend.
struct Segment
{
  float origin[3]{0, 0, 0};
  float direction[3]{0, 0, 1};
  float tnear = 0.0f;
  float tend  = 0.0f;
};

// The slab test, the one place the convention lives. The segment is closed
// (tnear and tend belong to it). The box is open along every axis where it
// has thickness and closed along an axis where it has none, and it is
// pierced when the segment has a point in it:
//   - touching does not count: a segment that grazes a face, an edge or a
//     corner of a box, or that ends or starts on its surface, does not pierce
//     it (Embree's own box test may or may not enter such a box, so counting
//     it would break the lower bound of Embree's visits);
//   - a zero-thickness box (a planar cluster, its two proper axes open) is
//     pierced where the segment crosses its plane strictly inside its
//     rectangle, and by a segment lying in the plane when it passes through
//     the rectangle's inside; a point box (closed on all three axes) when the
//     segment passes through the point;
//   - an empty box (min > max on an axis) or an empty segment (tend < tnear)
//     is never pierced.
// Each axis is worked out as t = (bound - origin) / direction in float (an
// IEEE division, no reciprocal, no multiply-add to contract), or, when the
// direction's component is exactly 0, by comparing the origin with the
// slab: the result has the same bits on every IEEE machine.
bool pierces(const Segment& segment, const nvcluster_AABB& box);

// No box: a ray that hit nothing.
inline constexpr uint32_t kNoBox = 0xffffffffu;

// The count of one ray that starts at tnear and ends at `end`, where
// `hitBox` is the cluster of the triangle it ends on (kNoBox for a miss,
// which ends at its maximum distance):
//   - a miss counts the boxes its whole segment pierces;
//   - a hit counts the boxes the segment pierces up to a margin before the
//     hit, plus the hit's own box (which contains the hit, so a traversal
//     that finds it must enter it) when that one is not already counted.
// The margin, 1e-5 of (scene diagonal + end + the origin's largest
// coordinate), is far above the float rounding of a hit distance (Embree's
// kernels differ in the last bits from ISA to ISA) and far below any
// distance that matters: without it, a box whose face holds the hit (a
// planar cluster, or coplanar clusters' overlapping boxes) would count or
// not by the hit's last bit. Every box counted before the margin is one a
// correct closest-hit traversal must enter, so for primary rays the count
// is a lower bound of any traversal's visits.
struct RayCount
{
  Segment  tested;  // the segment the boxes are tested against
  uint32_t hitBox = kNoBox;
};
RayCount rayCount(const float origin[3], const float direction[3], float tnear, float end, uint32_t hitBox,
                  float sceneDiagonal);

// The count of `ray` by testing every box: the reference that
// PierceStructure's accelerated count is checked against.
uint32_t countPiercedBruteForce(const RayCount& ray, std::span<const nvcluster_AABB> boxes);

// The hit box's share of a count: 1 unless the tested segment pierces it.
uint32_t hitBoxShare(const RayCount& ray, std::span<const nvcluster_AABB> boxes);

}  // namespace clusterlab
