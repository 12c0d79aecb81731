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

double throughputRatio(double twoLevelMrays, double flatMrays)
{
  return flatMrays > 0 ? twoLevelMrays / flatMrays : 0.0;
}

}  // namespace clusterlab
