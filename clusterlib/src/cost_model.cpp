// The cost terms too large to inline: the underfill table and the
// vertex-underfill model.
#include "cost_model.hpp"

#include "debug_assert.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace nvcluster {
namespace {

// m / divisor and m % divisor, stepped by one without dividing.
struct DivMod
{
  uint32_t quot;
  uint32_t rem;
  uint32_t divisor;

  DivMod(uint32_t m, uint32_t d) : quot(m / d), rem(m % d), divisor(d) {}
  void increment()
  {
    if(++rem == divisor)
    {
      rem = 0;
      ++quot;
    }
  }
  void decrement()
  {
    if(rem == 0)
    {
      rem = divisor;
      --quot;
    }
    --rem;
  }
};

}  // namespace

// With R = max - min > 0, every m >= T = min * ceil((min - 1) / R) is
// cuttable, so on the middle positions [T, n - T] every split is admissible
// and u(i) + u(n - i) repeats with period maxSize: one period is computed and
// copied. With R = 0 cuttable means "a multiple of min", which repeats
// everywhere. The edges are computed one by one.
void fillUnderfillTable(std::span<int32_t> table, uint32_t minSize, uint32_t maxSize, bool relaxed)
{
  const uint32_t n     = uint32_t(table.size());
  const uint64_t range = uint64_t(maxSize - minSize);
  int32_t*       out   = table.data();

  auto fillExactly = [&](uint32_t begin, uint32_t end) {
    // Counters for the left side (i items) and the right side (n - i items).
    DivMod leftMin(begin, minSize), rightMin(n - begin, minSize);
    DivMod leftMax(begin, maxSize), rightMax(n - begin, maxSize);
    for(uint32_t i = begin; i < end; ++i)
    {
      const bool leftCuttable  = uint64_t(leftMin.rem) <= uint64_t(leftMin.quot) * range;
      const bool rightCuttable = uint64_t(rightMin.rem) <= uint64_t(rightMin.quot) * range;
      const bool admissible    = i > 0 && (relaxed ? (leftCuttable || rightCuttable) : (leftCuttable && rightCuttable));
      const uint32_t underfill =
          (leftMax.rem ? maxSize - leftMax.rem : 0) + (rightMax.rem ? maxSize - rightMax.rem : 0);
      out[i] = admissible ? int32_t(underfill) : kNotAdmissible;
      leftMin.increment();
      leftMax.increment();
      rightMin.decrement();
      rightMax.decrement();
    }
  };

  const uint64_t allCuttableFrom = range == 0 ? 0 : uint64_t(minSize) * ((uint64_t(minSize) - 1 + range - 1) / range);
  const uint64_t middleBegin     = std::max<uint64_t>(allCuttableFrom, 1);
  // Exclusive end: positions i <= n - T, and i <= n - 1.
  const uint64_t middleEnd = n >= allCuttableFrom ? std::min<uint64_t>(n, n - allCuttableFrom + 1) : 0;
  if(middleEnd <= middleBegin + uint64_t(maxSize))
  {
    fillExactly(0, n);
    return;
  }
  const uint32_t begin = uint32_t(middleBegin), end = uint32_t(middleEnd);
  // The periodic middle holds more than one period and ends inside the table.
  NVCLUSTER_ASSERT(begin + maxSize < end && end <= n);
  fillExactly(0, begin + maxSize);  // the left edge and one period
  for(uint32_t filled = maxSize; begin + filled < end;)
  {
    const uint32_t count = std::min(filled, end - begin - filled);
    // The copy reads only filled positions and writes inside the middle.
    NVCLUSTER_ASSERT(count <= filled && begin + filled + count <= end);
    std::memcpy(out + begin + filled, out + begin, count * sizeof(int32_t));
    filled += count;
  }
  fillExactly(end, n);
}

// t1 = a^2 - 2 a Vmax + V (Vmax - 1) + Vmax; 1 when negative, else
// (2 (a - 1) sqrt(t1) + 2 a^2 - 2 a (Vmax + 1) + V (Vmax - 1) + Vmax + 1) / (Vmax - 1)^2.
float guessVertexClusters(float vertices, float cutVertices, float maxVertices)
{
  const float a  = cutVertices;
  const float t1 = a * a - 2.0f * a * maxVertices + vertices * (maxVertices - 1.0f) + maxVertices;
  if(t1 < 0.0f)
    return 1.0f;
  const float d = maxVertices - 1.0f;
  return (2.0f * (a - 1.0f) * std::sqrt(t1) + 2.0f * a * a - 2.0f * a * (maxVertices + 1.0f) +
          vertices * (maxVertices - 1.0f) + maxVertices + 1.0f) /
         (d * d);
}

// (2 (a - 1) sqrt(k) - 2 a + V + k + 1) / k.
float verticesPerCluster(float vertices, float cutVertices, float clusters)
{
  const float a = cutVertices, k = clusters;
  return (2.0f * (a - 1.0f) * std::sqrt(k) - 2.0f * a + vertices + k + 1.0f) / k;
}

float sideUnderfillCost(uint32_t m, uint32_t uniqueVertices, float averageCutVertices, const VertexUnderfillConfig& c)
{
  const float requiredByItems = float(m) / float(c.maxClusterSize);
  const float requiredByVertices =
      guessVertexClusters(float(uniqueVertices), averageCutVertices, float(c.maxClusterVertices));
  if(requiredByItems > requiredByVertices)
    return float(underfillItems(m, c.maxClusterSize)) * c.costUnderfill;
  const float k          = std::ceil(requiredByVertices - 1e-6f);
  const float perCluster = verticesPerCluster(float(uniqueVertices), averageCutVertices, k);
  const float missing    = k * float(c.maxClusterVertices) - perCluster * k + 0.5f;
  // Whole vertices, rounded down as a conversion to an integer would, but in
  // float: with a limit near 2^32 the count does not fit in 32 bits (the
  // fuzzer found it: undefined behaviour, 0 in practice).
  const float underfill = missing > 0.0f ? std::floor(missing) : 0.0f;
  return underfill * c.costUnderfillVertices;
}

}  // namespace nvcluster
