#include "base/rank_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace clusterlab {

std::vector<double> ranks(const std::vector<double>& values)
{
  std::vector<size_t> order(values.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<double> rank(values.size());
  for(size_t first = 0; first < order.size();)
  {
    size_t last = first;
    while(last + 1 < order.size() && values[order[last + 1]] == values[order[first]])
      ++last;
    const double shared = double(first + last) / 2.0 + 1.0;  // the mean of ranks first+1 .. last+1
    for(size_t k = first; k <= last; ++k)
      rank[order[k]] = shared;
    first = last + 1;
  }
  return rank;
}

std::optional<double> spearman(const std::vector<double>& x, const std::vector<double>& y)
{
  if(x.size() != y.size() || x.size() < 3)
    return std::nullopt;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double              mean = double(x.size() + 1) / 2.0;  // the mean rank, ties or not
  double                    sxy = 0, sxx = 0, syy = 0;
  for(size_t k = 0; k < x.size(); ++k)
  {
    sxy += (rx[k] - mean) * (ry[k] - mean);
    sxx += (rx[k] - mean) * (rx[k] - mean);
    syy += (ry[k] - mean) * (ry[k] - mean);
  }
  if(sxx == 0 || syy == 0)
    return std::nullopt;
  return sxy / std::sqrt(sxx * syy);
}

}  // namespace clusterlab
