#include "base/rank_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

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

namespace {

// Pearson of rank vectors: the numerator for one ordering of ry.
double centredProduct(const std::vector<double>& rx, const std::vector<double>& ry, const std::vector<size_t>& order,
                      double mean)
{
  double sxy = 0;
  for(size_t k = 0; k < rx.size(); ++k)
    sxy += (rx[k] - mean) * (ry[order[k]] - mean);
  return sxy;
}

}  // namespace

std::optional<double> spearmanPermutationP(const std::vector<double>& x, const std::vector<double>& y)
{
  const std::optional<double> observed = spearman(x, y);
  if(!observed)
    return std::nullopt;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const size_t              n    = x.size();
  const double              mean = double(n + 1) / 2.0;
  std::vector<size_t>       order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  // |rho| >= |observed| as |sxy| >= |observed sxy|, less a rounding margin.
  const double threshold = std::fabs(centredProduct(rx, ry, order, mean)) * (1.0 - 1e-12);
  uint64_t     atLeast = 0, orderings = 0;
  if(n <= 8)
  {
    do
    {
      ++orderings;
      atLeast += std::fabs(centredProduct(rx, ry, order, mean)) >= threshold ? 1 : 0;
    } while(std::next_permutation(order.begin(), order.end()));
    return double(atLeast) / double(orderings);
  }
  std::mt19937_64 engine(20261222u);  // fixed: the p of the same data never changes
  constexpr int   kShuffles = 20000;
  atLeast = 1, orderings = 1;  // the observed ordering itself
  for(int s = 0; s < kShuffles; ++s)
  {
    for(size_t i = n - 1; i > 0; --i)  // Fisher-Yates, spelled out so every library shuffles alike
      std::swap(order[i], order[size_t(engine() % (i + 1))]);
    ++orderings;
    atLeast += std::fabs(centredProduct(rx, ry, order, mean)) >= threshold ? 1 : 0;
  }
  return double(atLeast) / double(orderings);
}

double noiseCeiling(double splitHalfRho)
{
  return splitHalfRho > 0 ? std::sqrt(2.0 * splitHalfRho / (1.0 + splitHalfRho)) : 0.0;
}

}  // namespace clusterlab
