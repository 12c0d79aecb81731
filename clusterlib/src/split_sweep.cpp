// The split sweep, in two passes over a chunk:
//   1. backward: gather the chunk's boxes and their suffix unions (right boxes);
//   2. forward: grow the left box, and evaluate four positions at a time: their
//      boxes transposed to x, y, z lanes, then splitCost()'s arithmetic, lane
//      for lane.
// MAXPS and MINPS compute exactly "a > b ? a : b" and "a < b ? a : b", and
// every other operation is a single IEEE operation in the same order as the
// scalar code, so both paths give the same bits (a test compares them).
#include "split_sweep.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace nvcluster {
namespace {

// Box k of the scratch: lo xyz + pad, hi xyz + pad.
constexpr size_t kFloatsPerBox = 8;

float* growScratch(SweepScratch& scratch, uint32_t size)
{
  // Two arrays of boxes: the gathered boxes and the right boxes.
  const size_t need = 2 * size_t(size) * kFloatsPerBox + 8;
  if(scratch.boxes.size() < need)
    scratch.boxes.resize(need);
  return scratch.boxes.data();
}

// Positions [k, size) one at a time with the scalar model, the left box
// starting as l: the whole of the scalar sweep, and the tail of the SSE one.
void sweepScalarFrom(const SweepInput& in, const float* gathered, const float* right, uint32_t k, Aabb l,
                     SweepResult& best)
{
  for(; k < in.size; ++k)
  {
    const float*   g  = gathered + k * kFloatsPerBox;
    const float*   rk = right + k * kFloatsPerBox;
    const Aabb     rBox{{rk[0], rk[1], rk[2]}, {rk[4], rk[5], rk[6]}};
    const uint32_t i = in.chunkBegin + k;
    if(i > 0 && in.underfill[k] != kNotAdmissible)
    {
      float cost = splitCost(i, in.nodeCount, l, rBox, in.nodeHalfArea, uint32_t(in.underfill[k]), in.costUnderfill,
                             in.costOverlap);
      if(in.extra)
        cost += in.extra[k];
      if(cost < best.cost)
        best = SweepResult{cost, i, l, rBox};
    }
    l = unite(l, Aabb{{g[0], g[1], g[2]}, {g[4], g[5], g[6]}});
  }
}

}  // namespace

SweepResult sweepChunkScalar(const SweepInput& in, SweepScratch& scratch)
{
  float* gathered = growScratch(scratch, in.size);
  float* right    = gathered + size_t(in.size) * kFloatsPerBox;
  Aabb   r        = in.rightAfter;
  for(uint32_t k = in.size; k-- > 0;)
  {
    const nvcluster_AABB& b = in.boxes[in.items[k]];
    const Aabb            box{{b.bboxMin[0], b.bboxMin[1], b.bboxMin[2]}, {b.bboxMax[0], b.bboxMax[1], b.bboxMax[2]}};
    r = unite(r, box);
    for(int a = 0; a < 3; ++a)
    {
      gathered[k * kFloatsPerBox + size_t(a)]     = box.lo[a];
      gathered[k * kFloatsPerBox + 4 + size_t(a)] = box.hi[a];
      right[k * kFloatsPerBox + size_t(a)]        = r.lo[a];
      right[k * kFloatsPerBox + 4 + size_t(a)]    = r.hi[a];
    }
  }
  SweepResult best;
  best.cost = in.bound;
  sweepScalarFrom(in, gathered, right, 0, in.leftBefore, best);
  return best;
}

#if defined(__SSE2__)

namespace {

constexpr uint32_t kPrefetchDistance = 32;

struct Box4
{
  __m128 lo, hi;
};

inline Box4 loadUserBox(const nvcluster_AABB& b)
{
  // Two 16-byte loads inside the 24-byte box: min xyz (+ max x) and
  // (min z +) max xyz, shuffled to max xyz in lanes 0..2. Lane 3 is never read.
  const __m128 lo = _mm_loadu_ps(&b.bboxMin[0]);
  const __m128 hi = _mm_loadu_ps(&b.bboxMin[2]);
  return Box4{lo, _mm_shuffle_ps(hi, hi, _MM_SHUFFLE(3, 3, 2, 1))};
}

// Lanes 0..2 of four boxes' lo (or hi) rows to x, y, z vectors over the boxes.
inline void transpose3(__m128 a, __m128 b, __m128 c, __m128 d, __m128& x, __m128& y, __m128& z)
{
  const __m128 t0 = _mm_unpacklo_ps(a, b);  // ax bx ay by
  const __m128 t1 = _mm_unpacklo_ps(c, d);  // cx dx cy dy
  const __m128 t2 = _mm_unpackhi_ps(a, b);  // az bz ..
  const __m128 t3 = _mm_unpackhi_ps(c, d);  // cz dz ..
  x               = _mm_movelh_ps(t0, t1);
  y               = _mm_movehl_ps(t1, t0);
  z               = _mm_movelh_ps(t2, t3);
}

// halfArea() of one box whose sizes are in lanes 0..2, with the same operations.
inline float halfArea3(__m128 size)
{
  const __m128 yzx = _mm_shuffle_ps(size, size, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 zxy = _mm_shuffle_ps(size, size, _MM_SHUFFLE(3, 1, 0, 2));
  return _mm_cvtss_f32(_mm_add_ss(_mm_mul_ss(size, _mm_add_ss(yzx, zxy)), _mm_mul_ss(yzx, zxy)));
}

inline __m128 halfArea4(__m128 sx, __m128 sy, __m128 sz)
{
  return _mm_add_ps(_mm_mul_ps(sx, _mm_add_ps(sy, sz)), _mm_mul_ps(sy, sz));
}

template <bool kOverlap> SweepResult sweepSse(const SweepInput& in, SweepScratch& scratch)
{
  float* gathered = growScratch(scratch, in.size);
  float* right    = gathered + size_t(in.size) * kFloatsPerBox;
  {
    __m128 rLo = _mm_setr_ps(in.rightAfter.lo[0], in.rightAfter.lo[1], in.rightAfter.lo[2], 0.0f);
    __m128 rHi = _mm_setr_ps(in.rightAfter.hi[0], in.rightAfter.hi[1], in.rightAfter.hi[2], 0.0f);
    for(uint32_t k = in.size; k-- > 0;)
    {
      // Boxes are gathered in list order, which is random in memory for large
      // nodes: ask for them a few dozen items ahead.
      if(k >= kPrefetchDistance)
        _mm_prefetch(reinterpret_cast<const char*>(&in.boxes[in.items[k - kPrefetchDistance]]), _MM_HINT_T0);
      const Box4 b = loadUserBox(in.boxes[in.items[k]]);
      // MINPS(b, r) = b < r ? b : r, as unite(r, b) does.
      rLo = _mm_min_ps(b.lo, rLo);
      rHi = _mm_max_ps(b.hi, rHi);
      _mm_storeu_ps(gathered + k * kFloatsPerBox, b.lo);
      _mm_storeu_ps(gathered + k * kFloatsPerBox + 4, b.hi);
      _mm_storeu_ps(right + k * kFloatsPerBox, rLo);
      _mm_storeu_ps(right + k * kFloatsPerBox + 4, rHi);
    }
  }

  const __m128  nodeHalfArea = _mm_set1_ps(in.nodeHalfArea), costUnderfill = _mm_set1_ps(in.costUnderfill);
  const __m128  nf = _mm_set1_ps(float(in.nodeCount)), costOverlap = _mm_set1_ps(in.costOverlap);
  const __m128  zero     = _mm_setzero_ps();
  const __m128  infinity = _mm_set1_ps(std::numeric_limits<float>::infinity());
  const __m128i n4 = _mm_set1_epi32(int32_t(in.nodeCount)), lanes = _mm_setr_epi32(0, 1, 2, 3);
  const __m128i notAdmissible = _mm_set1_epi32(kNotAdmissible);

  SweepResult best;
  best.cost    = in.bound;
  __m128   lLo = _mm_setr_ps(in.leftBefore.lo[0], in.leftBefore.lo[1], in.leftBefore.lo[2], 0.0f);
  __m128   lHi = _mm_setr_ps(in.leftBefore.hi[0], in.leftBefore.hi[1], in.leftBefore.hi[2], 0.0f);
  uint32_t k   = 0;
  // Blocks of kBlock positions whose cost certainly exceeds the best so far
  // are skipped; the result is unchanged. For i in [a, b) the left box
  // contains left(a) and the right box contains right(b - 1), and float
  // rounding is monotone, so with non-negative cost weights each term of
  // cost(i) is at least its value for those boxes: the SAH terms
  // halfArea(left(a)) * a and halfArea(right(b - 1)) * (n - b + 1), the smallest
  // underfill of the block, and the overlap of left(a) with right(b - 1). The
  // overlap's extents are computed as (lo + d) - lo, which can round below d by
  // a few ulps of the coordinates: its bound takes off 8 ulps of the largest.
  constexpr uint32_t kBlock       = 16;
  const bool         prune        = in.costUnderfill >= 0.0f && in.costOverlap >= 0.0f;
  const __m128       overlapSlack = _mm_set1_ps(8.0f * std::numeric_limits<float>::epsilon() * in.maxAbsCoordinate);
  uint32_t           blockEnd     = 0;
  for(; k + 4 <= in.size; k += 4)
  {
    if(prune && k >= blockEnd && k + kBlock <= in.size)
    {
      blockEnd             = k + kBlock;
      const float* rLast   = right + (blockEnd - 1) * kFloatsPerBox;
      const __m128 rLastLo = _mm_loadu_ps(rLast), rLastHi = _mm_loadu_ps(rLast + 4);
      const float  a         = float(int32_t(in.chunkBegin + k));
      const float  rightSize = float(int32_t(in.nodeCount - (in.chunkBegin + blockEnd - 1)));
      float        bound = halfArea3(_mm_sub_ps(lHi, lLo)) * a + halfArea3(_mm_sub_ps(rLastHi, rLastLo)) * rightSize;
      int32_t      minUnderfill = in.underfill[k];
      for(uint32_t j = k + 1; j < blockEnd; ++j)
        minUnderfill = std::min(minUnderfill, in.underfill[j]);
      bound += in.nodeHalfArea * float(std::max(minUnderfill, 0)) * in.costUnderfill;
      if(in.costOverlap > 0.0f)
      {
        const __m128 lo     = _mm_max_ps(lLo, rLastLo);
        const __m128 extent = _mm_max_ps(_mm_sub_ps(_mm_sub_ps(_mm_min_ps(lHi, rLastHi), lo), overlapSlack), zero);
        bound += halfArea3(extent) * float(in.nodeCount) * in.costOverlap;
      }
      if(in.extra)
      {
        float minExtra = in.extra[k];
        for(uint32_t j = k + 1; j < blockEnd; ++j)
          minExtra = std::min(minExtra, in.extra[j]);
        bound += minExtra;
      }
      if(bound > best.cost)
      {
        for(; k < blockEnd; ++k)
        {
          lLo = _mm_min_ps(_mm_loadu_ps(gathered + k * kFloatsPerBox), lLo);
          lHi = _mm_max_ps(_mm_loadu_ps(gathered + k * kFloatsPerBox + 4), lHi);
        }
        k -= 4;  // the loop adds it back
        continue;
      }
    }
    // Left boxes of positions k..k+3: before adding box k, k+1, ...
    __m128 leftLo[4], leftHi[4];
    for(int j = 0; j < 4; ++j)
    {
      leftLo[j] = lLo;
      leftHi[j] = lHi;
      lLo       = _mm_min_ps(_mm_loadu_ps(gathered + (k + uint32_t(j)) * kFloatsPerBox), lLo);
      lHi       = _mm_max_ps(_mm_loadu_ps(gathered + (k + uint32_t(j)) * kFloatsPerBox + 4), lHi);
    }
    const float* r = right + k * kFloatsPerBox;
    __m128       lx0, ly0, lz0, lx1, ly1, lz1, rx0, ry0, rz0, rx1, ry1, rz1;
    transpose3(leftLo[0], leftLo[1], leftLo[2], leftLo[3], lx0, ly0, lz0);
    transpose3(leftHi[0], leftHi[1], leftHi[2], leftHi[3], lx1, ly1, lz1);
    transpose3(_mm_loadu_ps(r), _mm_loadu_ps(r + 8), _mm_loadu_ps(r + 16), _mm_loadu_ps(r + 24), rx0, ry0, rz0);
    transpose3(_mm_loadu_ps(r + 4), _mm_loadu_ps(r + 12), _mm_loadu_ps(r + 20), _mm_loadu_ps(r + 28), rx1, ry1, rz1);

    const __m128i ii  = _mm_add_epi32(_mm_set1_epi32(int32_t(in.chunkBegin + k)), lanes);
    const __m128  i   = _mm_cvtepi32_ps(ii);
    const __m128  ni  = _mm_cvtepi32_ps(_mm_sub_epi32(n4, ii));
    const __m128  haL = halfArea4(_mm_sub_ps(lx1, lx0), _mm_sub_ps(ly1, ly0), _mm_sub_ps(lz1, lz0));
    const __m128  haR = halfArea4(_mm_sub_ps(rx1, rx0), _mm_sub_ps(ry1, ry0), _mm_sub_ps(rz1, rz0));
    __m128        c   = _mm_add_ps(_mm_mul_ps(haL, i), _mm_mul_ps(haR, ni));
    const __m128i u   = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in.underfill + k));
    c                 = _mm_add_ps(c, _mm_mul_ps(_mm_mul_ps(nodeHalfArea, _mm_cvtepi32_ps(u)), costUnderfill));
    if constexpr(kOverlap)
    {
      auto overlapSize = [&](__m128 l0, __m128 l1, __m128 r0, __m128 r1) {
        const __m128 lo    = _mm_max_ps(l0, r0);
        const __m128 hiMin = _mm_min_ps(l1, r1);
        return _mm_sub_ps(_mm_add_ps(lo, _mm_max_ps(_mm_sub_ps(hiMin, lo), zero)), lo);
      };
      const __m128 haI =
          halfArea4(overlapSize(lx0, lx1, rx0, rx1), overlapSize(ly0, ly1, ry0, ry1), overlapSize(lz0, lz1, rz0, rz1));
      c = _mm_add_ps(c, _mm_mul_ps(_mm_mul_ps(haI, nf), costOverlap));
    }
    if(in.extra)
      c = _mm_add_ps(c, _mm_loadu_ps(in.extra + k));
    // Not admissible, or position 0 (no split): infinity, never below best.
    __m128i excluded = _mm_cmpeq_epi32(u, notAdmissible);
    excluded         = _mm_or_si128(excluded, _mm_cmpeq_epi32(ii, _mm_setzero_si128()));
    c = _mm_or_ps(_mm_and_ps(_mm_castsi128_ps(excluded), infinity), _mm_andnot_ps(_mm_castsi128_ps(excluded), c));
    if(_mm_movemask_ps(_mm_cmplt_ps(c, _mm_set1_ps(best.cost))))
    {
      alignas(16) float costs[4];
      _mm_store_ps(costs, c);
      for(uint32_t j = 0; j < 4; ++j)
        if(costs[j] < best.cost)
        {
          best.cost     = costs[j];
          best.position = in.chunkBegin + k + j;
        }
    }
  }
  // The boxes of the best position: its right box is stored, its left box is
  // the union before it.
  const bool bestInVectorPart = best.position != std::numeric_limits<uint32_t>::max();
  if(bestInVectorPart)
  {
    const uint32_t bestK = best.position - in.chunkBegin;
    const float*   rk    = right + bestK * kFloatsPerBox;
    best.right           = Aabb{{rk[0], rk[1], rk[2]}, {rk[4], rk[5], rk[6]}};
    best.left            = in.leftBefore;
    for(uint32_t j = 0; j < bestK; ++j)
    {
      const float* g = gathered + j * kFloatsPerBox;
      best.left      = unite(best.left, Aabb{{g[0], g[1], g[2]}, {g[4], g[5], g[6]}});
    }
  }
  // The last positions one at a time, with the scalar model.
  if(k < in.size)
  {
    float lo[4], hi[4];
    _mm_storeu_ps(lo, lLo);
    _mm_storeu_ps(hi, lHi);
    sweepScalarFrom(in, gathered, right, k, Aabb{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}, best);
  }
  return best;
}

}  // namespace

Aabb unionOfItemBoxes(const nvcluster_AABB* boxes, const uint32_t* items, uint32_t count)
{
  // Two accumulators, so that consecutive boxes do not wait for each other's
  // min and max; both are exact, so the union is the same in any order. The
  // prefetching part is a loop of its own, without a bound check per item.
  const __m128 emptyLo = _mm_set1_ps(kEmptyAabb.lo[0]), emptyHi = _mm_set1_ps(kEmptyAabb.hi[0]);
  __m128       lo0 = emptyLo, hi0 = emptyHi, lo1 = emptyLo, hi1 = emptyHi;
  uint32_t     k      = 0;
  const auto   addTwo = [&](uint32_t j) {
    const Box4 a = loadUserBox(boxes[items[j]]);
    const Box4 b = loadUserBox(boxes[items[j + 1]]);
    lo0          = _mm_min_ps(a.lo, lo0);
    hi0          = _mm_max_ps(a.hi, hi0);
    lo1          = _mm_min_ps(b.lo, lo1);
    hi1          = _mm_max_ps(b.hi, hi1);
  };
  for(; k + kPrefetchDistance + 2 <= count; k += 2)
  {
    _mm_prefetch(reinterpret_cast<const char*>(&boxes[items[k + kPrefetchDistance]]), _MM_HINT_T0);
    _mm_prefetch(reinterpret_cast<const char*>(&boxes[items[k + kPrefetchDistance + 1]]), _MM_HINT_T0);
    addTwo(k);
  }
  for(; k + 2 <= count; k += 2)
    addTwo(k);
  if(k < count)
  {
    const Box4 a = loadUserBox(boxes[items[k]]);
    lo0          = _mm_min_ps(a.lo, lo0);
    hi0          = _mm_max_ps(a.hi, hi0);
  }
  float l[4], h[4];
  _mm_storeu_ps(l, _mm_min_ps(lo0, lo1));
  _mm_storeu_ps(h, _mm_max_ps(hi0, hi1));
  return Aabb{{l[0], l[1], l[2]}, {h[0], h[1], h[2]}};
}

void unionsOfItemBlocks(const nvcluster_AABB* boxes, const uint32_t* items, uint32_t count, uint32_t firstBlockSize,
                        uint32_t blockSize, Aabb* out)
{
  // The high row is kept as loaded (min z, max xyz) and shuffled once per
  // block: lane 0 then holds max(min z), which is never read.
  const __m128 emptyLo = _mm_set1_ps(kEmptyAabb.lo[0]), emptyHi = _mm_set1_ps(kEmptyAabb.hi[0]);
  uint32_t     k = 0, blockEnd = std::min(firstBlockSize, count);
  while(k < count)
  {
    __m128 lo = emptyLo, hi = emptyHi;
    // The prefetching part is a loop of its own, without a bound check per item.
    const uint32_t prefetchEnd = std::min(blockEnd, count > kPrefetchDistance ? count - kPrefetchDistance : 0u);
    for(; k < prefetchEnd; ++k)
    {
      _mm_prefetch(reinterpret_cast<const char*>(&boxes[items[k + kPrefetchDistance]]), _MM_HINT_T0);
      const nvcluster_AABB& b = boxes[items[k]];
      lo                      = _mm_min_ps(_mm_loadu_ps(&b.bboxMin[0]), lo);
      hi                      = _mm_max_ps(_mm_loadu_ps(&b.bboxMin[2]), hi);
    }
    for(; k < blockEnd; ++k)
    {
      const nvcluster_AABB& b = boxes[items[k]];
      lo                      = _mm_min_ps(_mm_loadu_ps(&b.bboxMin[0]), lo);
      hi                      = _mm_max_ps(_mm_loadu_ps(&b.bboxMin[2]), hi);
    }
    float l[4], h[4];
    _mm_storeu_ps(l, lo);
    _mm_storeu_ps(h, hi);
    *out++   = Aabb{{l[0], l[1], l[2]}, {h[1], h[2], h[3]}};
    blockEnd = std::min(count, blockEnd + blockSize);
  }
}

SweepResult sweepChunk(const SweepInput& input, SweepScratch& scratch)
{
  return input.costOverlap != 0.0f ? sweepSse<true>(input, scratch) : sweepSse<false>(input, scratch);
}

#else

Aabb unionOfItemBoxes(const nvcluster_AABB* boxes, const uint32_t* items, uint32_t count)
{
  Aabb u = kEmptyAabb;
  for(uint32_t k = 0; k < count; ++k)
  {
    const nvcluster_AABB& b = boxes[items[k]];
    u = unite(u, Aabb{{b.bboxMin[0], b.bboxMin[1], b.bboxMin[2]}, {b.bboxMax[0], b.bboxMax[1], b.bboxMax[2]}});
  }
  return u;
}

void unionsOfItemBlocks(const nvcluster_AABB* boxes, const uint32_t* items, uint32_t count, uint32_t firstBlockSize,
                        uint32_t blockSize, Aabb* out)
{
  for(uint32_t begin = 0, size = firstBlockSize; begin < count; begin += size, size = blockSize)
    *out++ = unionOfItemBoxes(boxes, items + begin, std::min(size, count - begin));
}

SweepResult sweepChunk(const SweepInput& input, SweepScratch& scratch)
{
  return sweepChunkScalar(input, scratch);
}

#endif

}  // namespace nvcluster
