// The spread of a figure measured several times: what a timing is reported
// with, so that a reader can tell a real difference from the machine's noise.
#pragma once

#include <cstdint>
#include <vector>

namespace clusterlab {

// n samples: their median, extremes and quartiles. The quartiles
// interpolate linearly between order statistics (Hyndman and Fan's type 7,
// numpy's default): q1 of {1, 2, 3, 4} is 1.75. n = 0 gives all zeros.
struct Spread
{
  uint32_t n      = 0;
  double   median = 0.0, min = 0.0, max = 0.0, q1 = 0.0, q3 = 0.0;

  double iqr() const { return q3 - q1; }
};

Spread spreadOf(std::vector<double> samples);

// The p-th quantile (0 <= p <= 1) of sorted, non-empty `sorted`, type 7.
double quantileOfSorted(const std::vector<double>& sorted, double p);

}  // namespace clusterlab
