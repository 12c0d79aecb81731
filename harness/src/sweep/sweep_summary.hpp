// What a sweep concludes from its points: the metrics it can rank points by
// (--metric) and, per scene, the rank correlation of each deterministic
// metric with the measured two-level/flat time ratios ("which cost to
// trust").
#pragma once

#include "base/metric_catalogue.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// The choices of --metric (lower is better): the catalogue's metrics that
// rank points. Those of them with a direction are correlated with time.
const std::vector<const MetricInfo*>& sweepMetrics();
const MetricInfo*                     findSweepMetric(const std::string& name);
// "visits_per_ao_ray, ...": for the help and the error.
std::string sweepMetricNames();

// A record's value of `metric`; NaN when it has none (flat, or a null).
double metricOf(const nlohmann::json& record, const std::string& metric);

// Per scene, over its points with clusters: Spearman's rho of each metric
// with the primary and the AO time ratio (two-level time over flat time per
// ray, flat Mrays/s over two-level Mrays/s), null when undefined:
//   [{"scene": S, "points": N, "metrics": {"sa_ratio": {"primary_time_ratio": r, "ao_time_ratio": r}, ...}}]
nlohmann::json correlationSummary(const std::vector<nlohmann::json>& records);

// The summary as the terminal shows it.
std::string correlationTable(const nlohmann::json& summary);

}  // namespace clusterlab
