// The one table of what `clusterlab compare` looks at: which run.json method
// fields are gated (deterministic: the same on every CPU and thread count)
// and which are only reported (timing, and Embree's ISA-dependent visits).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace clusterlab {

enum class Worse
{
  lower,   // a smaller value is a regression (fill, hit agreement)
  higher,  // a larger value is a regression (areas, costs, pierced boxes)
  none     // no direction: the change is reported, never a regression
};

struct MetricRule
{
  const char* name;       // the field of a run.json `methods` entry
  bool        gated;      // false: reported with its change, never fails
  Worse       worse;      // which way is worse (gated metrics only)
  double      tolerance;  // relative change allowed in the worse direction
  const char* why;        // one line for the docs and --help
  bool        fraction;   // its values lie in [0, 1]; every compared metric is >= 0
};

// Every metric compare reads, gated ones first.
const std::vector<MetricRule>& compareMetrics();

// Tolerances by metric name: the table's defaults with `overrides` applied
// ("METRIC=VALUE", VALUE a relative tolerance >= 0). Throws
// std::invalid_argument naming a bad or unknown (or ungated) metric.
std::map<std::string, double> tolerancesWith(const std::vector<std::string>& overrides);

// `tolerances` kept for the metrics of `gate` alone (each METRIC or a
// comma-separated list of them), which then decide the verdict while the
// other gated metrics are reported; all of them when `gate` is empty.
// Throws std::invalid_argument for a name that is not a gated metric.
std::map<std::string, double> gatedBy(std::map<std::string, double> tolerances, const std::vector<std::string>& gate);

}  // namespace clusterlab
