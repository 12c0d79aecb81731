#include "measure/run_record.hpp"

namespace clusterlab {

void RayTotals::add(const TracedView& v)
{
  primarySeconds += v.times.primarySeconds;
  aoSeconds += v.times.aoSeconds;
  primaryRays += v.times.primaryRays;
  aoRays += v.times.aoRays;
  for(size_t p = 0; p < v.primary.hits.size(); ++p)
    if(v.primary.hits[p].triangle != kNoHit)
      aoSum += v.ao.empty() ? 1.0 : v.ao[p], ++aoPixels;
}

double RayTotals::primaryMrays() const
{
  return primarySeconds > 0 ? double(primaryRays) / primarySeconds * 1e-6 : 0.0;
}

double RayTotals::aoMrays() const
{
  return aoSeconds > 0 ? double(aoRays) / aoSeconds * 1e-6 : 0.0;
}

double RayTotals::meanAo() const
{
  return aoPixels ? aoSum / double(aoPixels) : 0.0;
}

namespace {

double medianOr(const std::vector<double>& samples, double otherwise)
{
  return samples.empty() ? otherwise : spreadOf(samples).median;
}

std::vector<double> pooled(const std::vector<MethodResult>& methods, std::vector<double> TimedSamples::*figure,
                           double own)
{
  std::vector<double> all;
  for(const MethodResult& m : methods)
    all.insert(all.end(), (m.timing.*figure).begin(), (m.timing.*figure).end());
  return all.empty() ? std::vector<double>{own} : all;
}

}  // namespace

namespace {

// The default estimator's ratio and interval when the repeats have their
// passes; else the repeats' median and range (1 without repeats).
RatioEstimate estimateOr(const TimedPasses& flat, const TimedPasses& twoLevel, const std::vector<double>& ratios)
{
  if(flat.repeats() > 0 && flat.repeats() == twoLevel.repeats())
    return estimateRatio(kDefaultTimingEstimator, flat, twoLevel);
  if(ratios.empty())
    return {};
  const Spread s = spreadOf(ratios);
  return {s.median, s.min, s.max};
}

}  // namespace

RatioEstimate MethodResult::primaryEstimate() const
{
  return estimateOr(timing.primaryFlat, timing.primaryTwoLevel, timing.primaryRatio);
}
RatioEstimate MethodResult::aoEstimate() const
{
  return estimateOr(timing.aoFlat, timing.aoTwoLevel, timing.aoRatio);
}
double MethodResult::primaryRatio() const
{
  return primaryEstimate().ratio;
}
double MethodResult::aoRatio() const
{
  return aoEstimate().ratio;
}
double MethodResult::primaryMraysTwoLevel() const
{
  return medianOr(timing.primaryMraysTwoLevel, twoLevel.primaryMrays());
}
double MethodResult::aoMraysTwoLevel() const
{
  return medianOr(timing.aoMraysTwoLevel, twoLevel.aoMrays());
}

double MethodResult::primaryMraysFlat(const FlatFigures& flat) const
{
  return medianOr(timing.primaryMraysFlat, flat.totals.primaryMrays());
}
double MethodResult::aoMraysFlat(const FlatFigures& flat) const
{
  return medianOr(timing.aoMraysFlat, flat.totals.aoMrays());
}

std::vector<double> flatPrimaryMrays(const FlatFigures& flat, const std::vector<MethodResult>& methods)
{
  return pooled(methods, &TimedSamples::primaryMraysFlat, flat.totals.primaryMrays());
}
std::vector<double> flatAoMrays(const FlatFigures& flat, const std::vector<MethodResult>& methods)
{
  return pooled(methods, &TimedSamples::aoMraysFlat, flat.totals.aoMrays());
}

double throughputRatio(double twoLevelMrays, double flatMrays)
{
  return flatMrays > 0 ? twoLevelMrays / flatMrays : 0.0;
}

}  // namespace clusterlab
