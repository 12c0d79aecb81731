// Whether the cost model and the clock agree on a run's methods. The model
// (cost_ratio_*, lower is cheaper) orders the clustered methods; the clock
// (the two-level/flat throughput ratio, higher is faster, with its
// interval, base/timing_estimators.hpp) orders them too. They disagree on a
// pair when the model calls one method cheaper and the clock's intervals
// separate the other way: the cheaper one's fastest estimate is below the
// dearer one's slowest. Overlapping intervals are no disagreement: the
// clock cannot tell them apart.
#pragma once

#include "base/timing_estimators.hpp"

#include <string>
#include <vector>

namespace clusterlab {

struct ModelAndClock
{
  std::string   method;
  double        modelled = 1.0;  // cost_ratio_* (lower is cheaper)
  RatioEstimate measured;        // throughput ratio (higher is faster)
};

struct Disagreement
{
  ModelAndClock cheaper, dearer;  // by the model
};

// Every pair the model and the clock order oppositely, in the order given.
std::vector<Disagreement> disagreements(const std::vector<ModelAndClock>& methods);

// One line for `kind` ("primary" or "AO"): the first disagreement and how
// many more; empty when they agree.
std::string disagreementLine(const std::string& kind, const std::vector<Disagreement>& found);

}  // namespace clusterlab
