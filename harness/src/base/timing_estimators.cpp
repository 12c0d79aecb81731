#include "base/timing_estimators.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "base/spread.hpp"

namespace clusterlab {
namespace {

double throughputRatio(double twoLevelRays, double twoLevelSeconds, double flatRays, double flatSeconds)
{
  if(!(twoLevelSeconds > 0) || !(flatSeconds > 0) || !(flatRays > 0))
    return 0.0;
  return (twoLevelRays / twoLevelSeconds) / (flatRays / flatSeconds);
}

double sum(const std::vector<double>& values)
{
  double total = 0.0;
  for(double v : values)
    total += v;
  return total;
}

bool sameTiles(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b, size_t repeats)
{
  if(a.size() != repeats || b.size() != repeats || repeats == 0)
    return false;
  for(size_t r = 0; r < repeats; ++r)
    if(a[r].empty() || a[r].size() != a[0].size() || b[r].size() != a[0].size())
      return false;
  return true;
}

// The median of the repeats' ratios, with their range.
template <class SecondsOf>
RatioEstimate medianOfRepeats(const TimedPasses& flat, const TimedPasses& twoLevel, SecondsOf&& secondsOf)
{
  std::vector<double> ratios;
  for(size_t r = 0; r < flat.repeats(); ++r)
    ratios.push_back(throughputRatio(twoLevel.rays[r], secondsOf(twoLevel, r), flat.rays[r], secondsOf(flat, r)));
  const Spread s = spreadOf(ratios);
  return {s.median, s.min, s.max};
}

// An estimate over the repeats in `use` (a mask), for the jackknife.
using MaskedEstimate = double (*)(const TimedPasses&, const TimedPasses&, const std::vector<bool>&);

double wallMinOver(const TimedPasses& flat, const TimedPasses& twoLevel, const std::vector<bool>& use)
{
  double flatBest = std::numeric_limits<double>::infinity(), twoLevelBest = flatBest;
  size_t flatAt = 0, twoLevelAt = 0;
  for(size_t r = 0; r < flat.repeats(); ++r)
    if(use[r])
    {
      if(flat.wallSeconds[r] < flatBest)
        flatBest = flat.wallSeconds[r], flatAt = r;
      if(twoLevel.wallSeconds[r] < twoLevelBest)
        twoLevelBest = twoLevel.wallSeconds[r], twoLevelAt = r;
    }
  return throughputRatio(twoLevel.rays[twoLevelAt], twoLevelBest, flat.rays[flatAt], flatBest);
}

double tileMinOver(const TimedPasses& flat, const TimedPasses& twoLevel, const std::vector<bool>& use)
{
  std::vector<std::vector<double>> flatTiles, twoLevelTiles;
  for(size_t r = 0; r < flat.repeats(); ++r)
    if(use[r])
      flatTiles.push_back(flat.tileWall[r]), twoLevelTiles.push_back(twoLevel.tileWall[r]);
  // The rays of every repeat are the same rays (the hits are deterministic).
  return throughputRatio(twoLevel.rays[0], sumOfTileMinima(twoLevelTiles), flat.rays[0], sumOfTileMinima(flatTiles));
}

// The estimate over every repeat, with the range over leaving each out.
RatioEstimate jackknifed(const TimedPasses& flat, const TimedPasses& twoLevel, MaskedEstimate estimate)
{
  const size_t      n = flat.repeats();
  std::vector<bool> use(n, true);
  RatioEstimate     e;
  e.ratio = e.low = e.high = estimate(flat, twoLevel, use);
  for(size_t left = 0; n > 1 && left < n; ++left)
  {
    use.assign(n, true);
    use[left]      = false;
    const double v = estimate(flat, twoLevel, use);
    e.low = std::min(e.low, v), e.high = std::max(e.high, v);
  }
  return e;
}

}  // namespace

namespace {

// Each estimator's run.json name and its few words, in enum order.
struct EstimatorText
{
  TimingEstimator estimator;
  const char*     name;
  const char*     summary;
};
constexpr EstimatorText kEstimatorTexts[] = {
    {TimingEstimator::wallMedian, "wall_median", "the median of the repeats' ratios, interval their range"},
    {TimingEstimator::cpuMedian, "cpu_median",
     "the median of the repeats' ratios of thread CPU time, interval their range"},
    {TimingEstimator::wallMin, "wall_min", "each side's fastest repeat, interval with each repeat left out in turn"},
    {TimingEstimator::tileMin, "tile_min",
     "each tile's fastest repeat, summed, interval with each repeat left out in turn"},
};

const EstimatorText& textOf(TimingEstimator estimator)
{
  for(const EstimatorText& t : kEstimatorTexts)
    if(t.estimator == estimator)
      return t;
  return kEstimatorTexts[0];  // unreachable: every enumerator has a row
}

}  // namespace

const char* estimatorName(TimingEstimator estimator)
{
  return textOf(estimator).name;
}

const char* estimatorSummary(TimingEstimator estimator)
{
  return textOf(estimator).summary;
}

double sumOfTileMinima(const std::vector<std::vector<double>>& repeats)
{
  if(repeats.empty())
    return 0.0;
  double total = 0.0;
  for(size_t t = 0; t < repeats[0].size(); ++t)
  {
    double best = repeats[0][t];
    for(const std::vector<double>& r : repeats)
      best = std::min(best, r[t]);
    total += best;
  }
  return total;
}

RatioEstimate estimateRatio(TimingEstimator estimator, const TimedPasses& flat, const TimedPasses& twoLevel)
{
  const size_t n = flat.repeats();
  if(n == 0 || twoLevel.repeats() != n || flat.wallSeconds.size() != n || twoLevel.wallSeconds.size() != n)
    throw std::invalid_argument("timing estimators: flat and two-level need the same repeats, at least one");
  const auto wallOf = [](const TimedPasses& p, size_t r) { return p.wallSeconds[r]; };
  switch(estimator)
  {
  case TimingEstimator::wallMedian:
    return medianOfRepeats(flat, twoLevel, wallOf);
  case TimingEstimator::cpuMedian:
    if(!sameTiles(flat.tileCpu, twoLevel.tileCpu, n))
      return medianOfRepeats(flat, twoLevel, wallOf);
    return medianOfRepeats(flat, twoLevel, [](const TimedPasses& p, size_t r) { return sum(p.tileCpu[r]); });
  case TimingEstimator::wallMin:
    return jackknifed(flat, twoLevel, wallMinOver);
  case TimingEstimator::tileMin:
    if(!sameTiles(flat.tileWall, twoLevel.tileWall, n))
      return medianOfRepeats(flat, twoLevel, wallOf);
    return jackknifed(flat, twoLevel, tileMinOver);
  }
  return {};
}

bool intervalWithin(TimingEstimator estimator, const TimedPasses& flat, const TimedPasses& twoLevel, double share)
{
  if(flat.repeats() < 3 || flat.repeats() != twoLevel.repeats())
    return false;
  const RatioEstimate e = estimateRatio(estimator, flat, twoLevel);
  return e.ratio - e.low <= share * e.ratio && e.high - e.ratio <= share * e.ratio;
}

}  // namespace clusterlab
