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

Verdict sequentialVerdict(const std::vector<double>& defaultRatios, const std::vector<double>& bestRatios)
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

  const double winStep = std::log(2.0 * kEffectWinShare), lossStep = std::log(2.0 * (1.0 - kEffectWinShare));
  const double faster = double(v.wins) * winStep + double(v.losses) * lossStep;
  const double slower = double(v.losses) * winStep + double(v.wins) * lossStep;
  const double upper  = std::log((1.0 - kSequentialBeta) / kSequentialAlpha);
  const double lower  = std::log(kSequentialBeta / (1.0 - kSequentialAlpha));
  v.decided           = true;
  if(faster >= upper)
    v.verdict = "faster";
  else if(slower >= upper)
    v.verdict = "slower";
  else if(faster <= lower && slower <= lower)
    v.verdict = "no difference";
  else
  {
    v.decided            = false;
    const uint32_t games = v.wins + v.losses;
    if(games > 0)
    {
      // The expected step of each ratio per round at the share of wins seen.
      const double share = double(v.wins) / double(games);
      const double stepF = share * winStep + (1.0 - share) * lossStep;
      const double stepS = (1.0 - share) * winStep + share * lossStep;
      double       more  = 0.0;
      if(stepF > 0)
        more = (upper - faster) / stepF;
      else if(stepS > 0)
        more = (upper - slower) / stepS;
      else  // both fall: toward "no difference", which needs both at the lower boundary
        more = std::max(stepF < 0 ? (faster - lower) / -stepF : 0.0, stepS < 0 ? (slower - lower) / -stepS : 0.0);
      v.roundsMore = uint32_t(std::min(std::ceil(more), 1e6));
    }
  }
  return v;
}

std::string decisionOf(const std::vector<Verdict>& verdicts)
{
  if(verdicts.empty())
    return "cannot tell";
  const auto count = [&](const char* verdict) {
    return std::count_if(verdicts.begin(), verdicts.end(), [&](const Verdict& v) { return v.verdict == verdict; });
  };
  if(count("faster") == std::ptrdiff_t(verdicts.size()))
    return "take the best";
  if(count("slower") > 0 || count("no difference") == std::ptrdiff_t(verdicts.size()))
    return "keep the default";
  return "cannot tell";
}

}  // namespace clusterlab::tune
