#include "base/spread.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab {

double quantileOfSorted(const std::vector<double>& sorted, double p)
{
  const double position = p * double(sorted.size() - 1);
  const size_t below    = size_t(std::floor(position));
  const size_t above    = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - double(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

Spread spreadOf(std::vector<double> samples)
{
  Spread s;
  if(samples.empty())
    return s;
  std::sort(samples.begin(), samples.end());
  s.n      = uint32_t(samples.size());
  s.min    = samples.front();
  s.max    = samples.back();
  s.median = quantileOfSorted(samples, 0.5);
  s.q1     = quantileOfSorted(samples, 0.25);
  s.q3     = quantileOfSorted(samples, 0.75);
  return s;
}

}  // namespace clusterlab
