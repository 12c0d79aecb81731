// What a sweep concludes from its points: the metrics it can rank points by
// (--metric) and, per scene, the rank correlation of each deterministic
// metric with the measured two-level/flat time ratios ("which cost to
// trust").
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// A per-point figure of points.jsonl where lower is better.
struct SweepMetric
{
  const char* name;  // the field of a record
  const char* unit;  // what it counts, for pictures and tables
};
// The choices of --metric, and the metrics correlated with time (all but
// cluster_count).
const std::vector<SweepMetric>& sweepMetrics();
const SweepMetric*              findSweepMetric(const std::string& name);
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
