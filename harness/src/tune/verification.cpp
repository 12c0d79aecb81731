#include "tune/verification.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab::tune {

double signTestP(uint32_t wins, uint32_t losses)
{
  const uint32_t n = wins + losses, k = std::min(wins, losses);
  if(n == 0)
    return 1.0;
  // P(X <= k) for X ~ Binomial(n, 1/2), doubled; binomials summed in double.
  double tail = 0.0, choose = 1.0;  // C(n, 0)
  for(uint32_t i = 0; i <= k; ++i)
  {
    tail += choose;
    choose = choose * double(n - i) / double(i + 1);
  }
  return std::min(1.0, 2.0 * tail / std::pow(2.0, double(n)));
}

Verdict verdictOf(const std::vector<double>& defaultRatios, const std::vector<double>& bestRatios)
{
  Verdict v;
  for(size_t r = 0; r < defaultRatios.size() && r < bestRatios.size(); ++r)
  {
    if(bestRatios[r] > defaultRatios[r])
      ++v.wins;
    else if(bestRatios[r] < defaultRatios[r])
      ++v.losses;
    else
      ++v.ties;
  }
  v.p = signTestP(v.wins, v.losses);
  if(v.p < kVerdictAlpha)
    v.verdict = v.wins > v.losses ? "faster" : "slower";
  return v;
}

}  // namespace clusterlab::tune
